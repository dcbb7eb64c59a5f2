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
# Measured, seeds 1-5 (plugins/mpc/tests/multi_point_comparison_test.cpp):
#   mpc       33 steps each, final loss 5.5e-10..1.2e-9, tracking_error_mean 5.02..5.38e-5 m
#   adaptive  46-177 steps, final loss 5.8e-9..1.5e-8, tracking_error_mean 7.13..9.75e-5 m
#   Welch: t = -7.45, df = 4.15, p = 1.5e-3 (the paper's p < 1e-3 is not reached: the
#   adaptive group's spread, seed 4's 177-step run, dominates; mpc is at the noise floor).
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
    plugin: adaptive                                  # defaults: initial_estimate probe, gain 1

output:
  frames_every: 0
  log: true
