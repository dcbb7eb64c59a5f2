# 2D pre-tension (paper Sec. IV-B4, setup.md "Pre-tension"), driven by the authors' simple
# gradient law (jacobian_transpose). Task: stretch the distance between markers 93 and 105 by
# 10 % while both stay on the line through their initial positions.
#
# Model: the authors' 121-node PD sheet (E = 1e4 Pa, 10 kg). Plant (sim_tissue world): the
# same sheet on a grid twice as fine (441 nodes), stiffer (E = 1.2e4 Pa) and as light as the
# authors' SOFA plant (0.1 kg total: density 10 kg/m^3 at 1 m thickness), stepped dynamically
# in 5 Newton substeps per control period, with 10 um marker noise. So model and plant differ
# in mesh, material and dynamics.
#
# Tuning: the task is ill-conditioned for a gradient law. The loop matrix
# J_plant J_model^T Q has eigenvalues spread by a factor of 150-300 for any choice of weights
# (the rotation of the marker pair is hard to produce). With the distance weighted 10x the
# line deviations, gain 500 puts the fast mode at gain * dt * lambda_max ~ 2 (near the
# stability edge) and the slow mode at ~0.7 s; it is achieved in about 370 steps (seeds 1-3:
# 387, 351, 367) without actions stuck at the speed bound. Much higher gains chatter at the
# bound; a plant as heavy as the model (density 1000) makes the loop excite the sheet's first
# mode (about 5 Hz). The law does not limit strain: the largest area ratio reaches about 1.87
# near the tools (the MPC's limit is 1.4). Details: docs/plugins/jacobian_transpose.md.
#
#   softafford run configs/paper/pretension_jt.yaml
name: pretension_jt
seed: 1
dt: 0.01
max_steps: 1500

stop:
  # Distance within 0.1 mm of its target, both markers within 0.1 mm of their line.
  feature_error_below: [1.0e-4, 1.0e-4, 1.0e-4]
  hold_steps: 5

model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]          # bottom row (y = 0)
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
  density: 1000.0
  step: {solver: local_global, iterations: 10, fixed_budget: true}  # the authors' 10 PD iterations

world:
  plugin: sim_tissue
  model:
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.005}
    fixed: {plane: {point: [0.0, 0.0], normal: [0.0, 1.0], tolerance: 1.0e-6}}
    youngs_modulus: 1.2e4                             # plant differs from the model
    poisson_ratio: 0.4
    density: 10.0                                     # 0.1 kg in all, as the SOFA plant
    dt: 0.002                                         # 5 substeps per control period
    step: {solver: newton, iterations: 20, tolerance: 1.0e-9}
  damping: 0.1                                        # 1/s, as the SOFA plant's Rayleigh mass
  grasp_radius: 0.0051                                # node under the contact + 2 edge neighbours
  noise_sigma: 1.0e-5                                 # m, motion-capture noise
  index_mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}

contacts: [55, 98]
markers: [93, 105]

features:
  - plugin: distance
    markers: [0, 1]
    target_factor: 1.10
    line_deviation: true
    weights: [10.0]                                   # distance; the deviations get line_weight
    line_weight: 1.0

controller:
  plugin: jacobian_transpose
  gain: 500.0                                         # 1/s
  jacobian: static

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)

output:
  frames_every: 0
  log: true
