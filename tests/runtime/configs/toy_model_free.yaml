# Runtime test: a model-free controller, no model; node indices resolved by the world.
name: toy_model_free
max_steps: 300
stop:
  loss_reduction: 1.0e-6
world:
  plugin: test_world
contacts: [12]
markers: [{position: [0.05, 0.05]}]
features:
  - plugin: test_feature
    offset: [0.003, 0.002]
controller:
  plugin: test_controller
  gain: 0.5
limits:
  max_action_norm: 0.001
