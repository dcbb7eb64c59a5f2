# Two ur arms against two fake controllers (plugins/ur/tests/ur_run_test.cpp sets the ports): a
# model-less bench pipeline with the test sensor (markers at rest), so every step moves each
# contact by limits.max_action_norm along tissue +x = base +y of its arm.
name: ur_bench
dt: 0.01
max_steps: 300
stop: {fixed_duration: true}
sensor: {plugin: test_sensor}
actuators:
  - plugin: ur
    host: 127.0.0.1
    rtde_port: 30004  # replaced by the test
    script_port: 30002
    frequency: 500
    stale_timeout: 1.0
    watchdog: 0.2
    tissue_to_base: {rotation: [0, -1, 0, 1, 0, 0, 0, 0, 1], translation: [0.5, -0.2, 0.3]}
    limits: {max_step: 0.001, max_speed: 0.1, max_acceleration: 20.0,
             workspace_min: [0.3, -0.4, 0.2], workspace_max: [0.7, 0.0, 0.5]}
  - plugin: ur
    host: 127.0.0.1
    rtde_port: 30004
    script_port: 30002
    frequency: 500
    stale_timeout: 1.0
    watchdog: 0.2
    tissue_to_base: {rotation: [0, -1, 0, 1, 0, 0, 0, 0, 1], translation: [0.5, -0.3, 0.3]}
    limits: {max_step: 0.001, max_speed: 0.1, max_acceleration: 20.0,
             workspace_min: [0.3, -0.4, 0.2], workspace_max: [0.7, 0.0, 0.5]}
actuator_contacts: [[0], [1]]        # each arm drives one contact
contacts: [{position: [0.0, 0.05]}, {position: [0.1, 0.05]}]
markers: [{position: [0.05, 0.05]}, {position: [0.05, 0.08]}]
features:
  - plugin: test_feature
controller:
  plugin: test_controller
limits:
  max_action_norm: 0.0005
