# Runtime test: model-based gradient descent on the toy linear tissue.
name: toy_model_based
seed: 1
dt: 0.01
max_steps: 400
stop:
  feature_error_below: [1.0e-5]
model:
  plugin: test_model
  cells: 4
world:
  plugin: test_world
  cells: 4
contacts: [12, 14]
markers: [7, 17]
features:
  - plugin: test_feature
    offset: [0.004, 0.0]
controller:
  plugin: test_controller
  use_model: true
  gain: 0.5
limits:
  max_action_norm: 0.001
