# Pre-tension on the bench (paper Sec. V; setup.md "Pre-tension" and "Bench"): stretch the
# distance between markers 93 and 105 by 15 % (x 1.15 on the bench, x 1.10 in simulation)
# while both stay on the line through their initial positions; two UR10e arms hold contacts
# 77 (left edge) and 118 (top edge) of the 0.13 x 0.13 m phantom (setup.md's second pair),
# Qualisys tracks the two markers. The first pair, {55, 98}, does not reach x 1.15 within the
# strain limit on the fake bench's phantom (measured: 1991 steps, loss 4.4e-6, the model's
# det F at the 1.4 bound; without the limit 463 steps, the phantom's det F 2.32). A 2D pipeline: the phantom is the tissue frame's z = 0 plane (each arm's `plane`
# default), the mocap transform takes QTM's frame to it. The simulated counterpart is
# configs/paper/pretension_mpc.yaml (same grid numbering: node = row * 11 + col).
#
# Before a run on real arms: docs/hardware.md (calibration, the safety checklist, faults).
# Against the loopback fakes (tests/fakes/bench_pipeline_test.cpp):
#
#   softafford run configs/hardware/pretension_bench.yaml --realtime \
#     --set sensor.host=127.0.0.1 --set sensor.port=PORT \
#     --set actuators[0].host=127.0.0.1 --set actuators[0].rtde_port=PORT \
#     --set actuators[0].script_port=PORT   (and the same for actuators[1])
name: pretension_bench
seed: 1
dt: 0.05                                              # s, control period (see above)
max_steps: 2000
target_frames: 10                                     # the distance target from 10 mocap frames

stop:
  # Distance within 0.1 mm of its target, both markers within 0.1 mm of their line.
  feature_error_below: [1.0e-4, 1.0e-4, 1.0e-4]
  hold_steps: 5

model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.13, 0.13], spacing: 0.013}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]          # bottom row (y = 0), clamped on the bench
  youngs_modulus: 5.0e3                               # setup.md "Bench": not calibrated
  poisson_ratio: 0.4
  density: 1000.0
  step: {solver: local_global, iterations: 10, fixed_budget: true}

sensor:
  plugin: qualisys
  host: 192.168.10.20                                 # the QTM computer
  port: 22223                                         # QTM base port 22222 + 1 (little-endian)
  labels: [m93, m105]                                 # QTM labels of markers 93, 105
  frequency: 200                                      # Hz
  # p_tissue = R p_mocap + t: the phantom lies flat, its x along QTM's y, its normal QTM's z.
  rotation: [0, 1, 0,  -1, 0, 0,  0, 0, 1]
  translation: [-0.10, 0.30, -0.02]

actuators:
  - plugin: ur                                        # left arm, holds contact 77
    host: 192.168.10.31
    rtde_port: 30004
    script_port: 30002
    frequency: 500                                    # e-Series (UR10e)
    watchdog: 0.25                                    # s: 5 control periods
    stale_timeout: 0.2
    tissue_to_base: {rotation: [0, -1, 0,  1, 0, 0,  0, 0, 1], translation: [0.591, -0.20, 0.30]}
    limits: {max_step: 0.001, max_speed: 0.05, max_acceleration: 10.0,
             workspace_min: [0.45, -0.25, 0.25], workspace_max: [0.60, -0.15, 0.35]}
    servo: {time: 0.002}                              # e-Series cycle
  - plugin: ur                                        # arm beyond the top edge, holds contact 118
    host: 192.168.10.32
    rtde_port: 30004
    script_port: 30002
    frequency: 500
    watchdog: 0.25                                    # s: 5 control periods
    stale_timeout: 0.2
    tissue_to_base: {rotation: [-1, 0, 0,  0, -1, 0,  0, 0, 1], translation: [0.604, 0.33, 0.30]}
    limits: {max_step: 0.001, max_speed: 0.05, max_acceleration: 10.0,
             workspace_min: [0.45, 0.15, 0.25], workspace_max: [0.60, 0.25, 0.35]}
    servo: {time: 0.002}
actuator_contacts: [[0], [1]]                         # one contact per arm

contacts: [77, 118]
markers: [93, 105]

features:
  - plugin: distance
    markers: [0, 1]
    target_factor: 1.15
    line_deviation: true
    weights: [10.0]
    line_weight: 1.0

controller:
  plugin: mpc
  horizon: 3
  discount: 0.9
  algorithm: LD_SLSQP
  jacobian: static

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)
  sensor_timeout: 0.25                                # s: no new mocap frame -> stop, exit 3
  strain_limit: {measure: area_ratio, min: 0.0, max: 1.4}   # det F of every model triangle

output:
  frames_every: 0
  log: true
