# Multi-point (paper Sec. IV, Figs. 14 and 18; issue 10, experiment 4) on the 3D sheet: the
# 0.1 x 0.1 m sheet as a triangle surface in 3D (corotational membrane + bending, pd), bottom
# edge fixed, no gravity; four markers {48, 52, 92, 96} to a target pattern in 3D, kappa in
# R^12, with two contacts {66, 76} on the left and right edges moving in 3D.
#
# The pattern is reachable by construction: it is the plant's own rest state with contact 66
# moved by (-3, 2, 4) mm and contact 76 by (3, 4, -3) mm, out of the plane too (to 1 um;
# plugins/adaptive/tests/plant_pattern_test.cpp rebuilds this world, applies that
# displacement and checks these numbers). The controller does not know the displacement.
#
# The controller is a choice section (docs/pipeline-choices.md): `mpc` (default) and the
# `adaptive` baseline, with the action bound in `limits:` shared; swap with
# `--set controller.use=adaptive` (the `model:`, the authors' 121-node grid as a surface, is
# for mpc; `adaptive` never reads it). Seeds: `--set seed=N` changes the marker noise. Plant:
# 441 nodes, E = 1.2e4 Pa vs the model's 1e4, 0.1 kg, 10 um noise.
#
# Tuning of mpc: as multi_point_2d.yaml (horizon 3, discount 0.9, SLSQP, static Jacobian).
# adaptive: gain 0.4 instead of the plugin's 1. Its loop is e' = (I - gain M J_hat^T Q) e
# (Q = I here), stable only for gain < 2 / lambda_max and free of overshoot for gain <=
# 1 / lambda_max, lambda the eigenvalues of J_hat^T J_hat. The probed J_hat of seeds 1-5 has
# lambda_max = 2.15, 2.15, 2.24, 2.51, 2.40 on this sheet (the out-of-plane motion of the
# edge contacts carries the nearby markers almost one to one; on the 2D sheet lambda_max =
# 1.61, where gain 1 is stable). With gain 1 the top mode grows, and seed 4 (lambda_max 2.51)
# sat in a two-cycle at the action bound from step 45 to step 177; that run's length diluted
# its 12 probe steps (tracking error 1.9e-4 m each, J_hat still zero) and made the group's
# spread (measured then: 46-177 steps, tracking_error_mean 7.13..9.75e-5 m, Welch p = 1.5e-3).
# gain 0.4 ~ 1 / lambda_max: 1 - gain lambda within [-0.004, 0.96] for every measured mode.
# Measured, seeds 1-5 (plugins/mpc/tests/multi_point_comparison_test.cpp):
#   mpc       33 steps each, final loss 5.5e-10..1.2e-9, tracking_error_mean 5.02..5.38e-5 m
#   adaptive  59-78 steps, final loss 9.1e-9..1.1e-8, tracking_error_mean 7.39..8.51e-5 m
#   Welch: t = -12.83, df = 4.83, p = 6.4e-5 (< 1e-3, the paper's finding). Without the
#   first 12 steps (adaptive's probes) in both groups: 4.87e-5 vs 5.90e-5 m, t = -5.75,
#   df = 7.2: the probe phase is a large part of the difference, not all of it.
#
#   softafford run configs/paper/multi_point_3d.yaml --set seed=2
#   softafford run configs/paper/multi_point_3d.yaml --set seed=2 --set controller.use=adaptive
name: multi_point_3d
seed: 1
dt: 0.01
max_steps: 1000

stop:
  # Every marker coordinate within 0.1 mm of its target (noise: 10 um).
  feature_error_below: [1.0e-4]
  hold_steps: 5

model:
  plugin: pd
  mesh: {generate: rectangle_surface, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]          # bottom row (y = 0)
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
  density: 1000.0
  step: {solver: local_global, iterations: 10, fixed_budget: true}

world:
  plugin: sim_tissue
  model:
    plugin: pd
    mesh: {generate: rectangle_surface, size: [0.1, 0.1], spacing: 0.005}
    fixed: {plane: {point: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0], tolerance: 1.0e-6}}
    youngs_modulus: 1.2e4                             # plant differs from the model
    poisson_ratio: 0.4
    density: 10.0                                     # 0.1 kg in all, as the SOFA plant
    dt: 0.002                                         # 5 substeps per control period
    step: {solver: newton, iterations: 20, tolerance: 1.0e-9}
  damping: 0.1                                        # 1/s
  grasp_radius: 0.0051                                # node under the contact + 2 edge neighbours
  noise_sigma: 1.0e-5                                 # m, motion-capture noise

contacts: [66, 76]
markers: [48, 52, 92, 96]

features:
  - plugin: multi_point
    targets: [0.039928, 0.040706, 0.000544, 0.081460, 0.041929, -0.001569,
              0.039137, 0.079894, 0.001391, 0.080956, 0.081337, -0.001409]

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)

controller:
  use: mpc
  mpc:
    plugin: mpc
    horizon: 3
    discount: 0.9
    algorithm: LD_SLSQP
    jacobian: static
  adaptive:
    plugin: adaptive                                  # initial_estimate probe (the default)
    gain: 0.4                                         # ~ 1 / lambda_max (see the header)

output:
  frames_every: 0
  log: true
