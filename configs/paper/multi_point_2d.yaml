# Multi-point (paper Sec. IV, Figs. 14 and 18; issue 10, experiment 4) on the 2D sheet: four
# markers {48, 52, 92, 96} (the corners of a 4 x 4 cm square) to a target pattern, kappa in
# R^8, with two contacts {66, 76} on the left and right edges (row 6).
#
# The pattern is reachable by construction: it is the plant's own rest state with contact 66
# moved by (-3, 2) mm and contact 76 by (3, 4) mm (to 1 um;
# plugins/adaptive/tests/plant_pattern_test.cpp rebuilds this world, applies that
# displacement and checks these numbers). The controller does not know the displacement.
#
# The controller is a choice section (docs/pipeline-choices.md): `mpc` (default) and the
# `adaptive` baseline, with the action bound in `limits:` shared; swap with
# `--set controller.use=adaptive` (the `model:` is for mpc; `adaptive` never reads it). Seeds:
# `--set seed=N` changes the marker noise. Plant and model as configs/paper/pretension_jt.yaml.
#
# Tuning of mpc: horizon 3, discount 0.9, SLSQP, static Jacobian (horizon 1 and 5 give the same
# tracking error within 1 %; `jacobian: step` does not converge on the 3D sheet).
# Measured, seeds 1-5 (plugins/mpc/tests/multi_point_comparison_test.cpp):
#   mpc       27-28 steps, final loss 3.3e-10..1.0e-9, tracking_error_mean 4.20..4.52e-5 m
#   adaptive  54-59 steps, final loss 4.4e-9..9.0e-9,  tracking_error_mean 5.61..5.96e-5 m
#   Welch (softafford compare MPC --vs ADAPTIVE): t = -16.8, df = 7.9, p = 1.7e-7.
#
#   softafford run configs/paper/multi_point_2d.yaml --set seed=2
#   softafford run configs/paper/multi_point_2d.yaml --set seed=2 --set controller.use=adaptive
name: multi_point_2d
seed: 1
dt: 0.01
max_steps: 1000

stop:
  # Every marker coordinate within 0.1 mm of its target (noise: 10 um).
  feature_error_below: [1.0e-4]
  hold_steps: 5

model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]          # bottom row (y = 0)
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
  density: 1000.0
  step: {solver: local_global, iterations: 10, fixed_budget: true}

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
  damping: 0.1                                        # 1/s
  grasp_radius: 0.0051                                # node under the contact + 2 edge neighbours
  noise_sigma: 1.0e-5                                 # m, motion-capture noise

contacts: [66, 76]
markers: [48, 52, 92, 96]

features:
  - plugin: multi_point
    targets: [0.039795, 0.040273, 0.080896, 0.041195, 0.039548, 0.079344, 0.080078, 0.080476]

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
