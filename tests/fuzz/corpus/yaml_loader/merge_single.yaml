defaults: &model
  plugin: pd
  youngs_modulus: 1.0e4
world: {model: {<<: *model, youngs_modulus: 1.2e4}}
