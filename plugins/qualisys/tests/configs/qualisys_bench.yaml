# Bench-style pipeline: the qualisys sensor (pointed at the fake QTM server with
# --set sensor.port=N) and two test actuators. The test sets max_steps.
name: qualisys_bench
max_steps: 50
stop: {loss_below: 1.0e-12}  # not reached: runs end at max_steps or on a fault
sensor:
  plugin: qualisys
  host: 127.0.0.1
  port: 22223
  labels: [left, right]
  frequency: 100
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
  sensor_timeout: 2.0  # generous: a loaded machine must not fault the streaming test
