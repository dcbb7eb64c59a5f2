# Multi-point on the bench (paper Sec. V; setup.md "Bench"): the 0.13 x 0.13 m phantom held by
# two UR10e arms, four passive markers tracked by Qualisys, kappa in R^12 (four markers in 3D
# to a target pattern). The simulated counterpart is configs/paper/multi_point_3d.yaml (same
# grid numbering: node = row * 11 + col, 11 x 11 nodes, here at 0.013 m spacing).
#
# Before a run on real arms: docs/hardware.md (calibrating `rotation`/`translation` of the
# sensor and `tissue_to_base` of each arm, the safety checklist, what each fault does). The
# addresses below are the bench's; every one is a key, so the same file runs against the
# loopback fakes:
#
#   softafford run configs/hardware/multi_point_bench.yaml --realtime \
#     --set sensor.host=127.0.0.1 --set sensor.port=PORT \
#     --set actuators[0].host=127.0.0.1 --set actuators[0].rtde_port=PORT \
#     --set actuators[0].script_port=PORT   (and the same for actuators[1])
#
# Targets: the pattern of the fake bench's phantom (tests/fakes/bench_tissue_3d.yaml) with
# contact 66 moved by (-3, 2, 4) mm and contact 76 by (3, 4, -3) mm, listed to 1 um
# (tests/fakes/bench_pattern_test.cpp rebuilds it). On the real phantom, record the pattern
# (or give a new one with --set features[0].targets=[...]) before running.
#
# Measured against the fakes (tests/fakes/bench_pipeline_test.cpp): see that test's comments.
name: multi_point_bench
seed: 1
dt: 0.05                                              # s, control period (see above)
max_steps: 400

stop:
  # Every marker coordinate within 0.1 mm of its target (Qualisys: sub-millimetre).
  feature_error_below: [1.0e-4]
  hold_steps: 5

model:
  plugin: pd
  mesh: {generate: rectangle_surface, size: [0.13, 0.13], spacing: 0.013}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]          # bottom row (y = 0), clamped on the bench
  youngs_modulus: 5.0e3                               # setup.md "Bench": not calibrated
  poisson_ratio: 0.4
  density: 1000.0
  step: {solver: local_global, iterations: 10, fixed_budget: true}

sensor:
  plugin: qualisys
  host: 192.168.10.20                                 # the QTM computer
  port: 22223                                         # QTM base port 22222 + 1 (little-endian)
  labels: [m48, m52, m92, m96]                        # QTM labels of markers 48, 52, 92, 96
  frequency: 200                                      # Hz
  # p_tissue = R p_mocap + t: the phantom lies flat, its x along QTM's y, its normal QTM's z.
  rotation: [0, 1, 0,  -1, 0, 0,  0, 0, 1]
  translation: [-0.10, 0.30, -0.02]

actuators:
  - plugin: ur                                        # left arm, holds contact 66
    host: 192.168.10.31
    rtde_port: 30004
    script_port: 30002
    frequency: 500                                    # e-Series (UR10e)
    watchdog: 0.25                                    # s: 5 control periods
    stale_timeout: 0.2
    tissue_to_base: {rotation: [0, -1, 0,  1, 0, 0,  0, 0, 1], translation: [0.578, -0.20, 0.30]}
    limits: {max_step: 0.001, max_speed: 0.05, max_acceleration: 10.0,
             workspace_min: [0.45, -0.25, 0.25], workspace_max: [0.60, -0.15, 0.35]}
    servo: {time: 0.002}                              # e-Series cycle
  - plugin: ur                                        # right arm, holds contact 76
    host: 192.168.10.32
    rtde_port: 30004
    script_port: 30002
    frequency: 500
    watchdog: 0.25                                    # s: 5 control periods
    stale_timeout: 0.2
    tissue_to_base: {rotation: [0, 1, 0,  -1, 0, 0,  0, 0, 1], translation: [0.422, 0.33, 0.30]}
    limits: {max_step: 0.001, max_speed: 0.05, max_acceleration: 10.0,
             workspace_min: [0.45, 0.15, 0.25], workspace_max: [0.60, 0.25, 0.35]}
    servo: {time: 0.002}
actuator_contacts: [[0], [1]]                         # one contact per arm

contacts: [66, 76]
markers: [48, 52, 92, 96]

features:
  - plugin: multi_point
    targets: [0.051960, 0.052294, 0.000540, 0.105484, 0.053713, -0.001573,
              0.051042, 0.102999, 0.001392, 0.104944, 0.104681, -0.001419]

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)
  sensor_timeout: 0.25                                # s: no new mocap frame -> stop, exit 3

controller:
  plugin: mpc
  horizon: 3
  discount: 0.9
  algorithm: LD_SLSQP
  jacobian: static

output:
  frames_every: 0
  log: true
