# Runtime test: bench-style pipeline with a separate sensor and two actuators.
name: toy_bench
max_steps: 5
stop: {loss_below: 1.0e-12}  # not reached in 5 steps: these tests end at max_steps
sensor:
  plugin: test_sensor
  drop_every: 2
actuators:
  - plugin: test_actuator
  - plugin: test_actuator
actuator_contacts: [[0], [1]]
contacts: [{position: [0.0, 0.05]}, {position: [0.1, 0.05]}]
markers: [{position: [0.05, 0.05]}, {position: [0.05, 0.08]}]
features:
  - plugin: test_feature
controller:
  plugin: test_controller
limits:
  max_action_norm: 0.0005
