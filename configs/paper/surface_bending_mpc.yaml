# Surface with bending (paper Sec. IV-C3, Fig. 11; issue 10, experiment 6): the 0.1 x 0.1 m
# sheet as a triangle surface in 3D (corotational membrane + bending, pd), bottom edge fixed,
# under gravity -9.8 m/s^2 out of its plane (z), so that bending carries the sheet's weight;
# two contacts on the top edge {113, 117}, four edge markers {44, 54, 88, 98} (left and right
# edges, rows 4 and 8) to target positions in 3D (kappa in R^12, the loss of eq. 32).
#
# Both the model and the plant start from their own static equilibrium under gravity with the
# tools holding the contacts at rest (pd `settle: true`): the sheet sags between its pinned
# bottom edge (one fixed node row is a pin line for the hinges) and the two tools.
#
# The targets are reachable by construction: the plant's own settled state with contact 113
# moved by (-4, 3, 10) mm and contact 117 by (4, 2, -6) mm, out of the plane (to 1 um;
# plugins/adaptive/tests/plant_pattern_test.cpp rebuilds this world, applies that
# displacement and checks these numbers). The controller does not know the displacement.
#
# Plant: 441 nodes, E = 1.2e4 Pa and bending 0.6 J vs the model's 1e4 Pa and 0.5 J, 0.1 kg
# (both), 10 um noise. The controller is a choice section (docs/pipeline-choices.md): `mpc`
# (default) and the `adaptive` baseline; `--set controller.use=adaptive`.
# Tuning of mpc: as multi_point_3d.yaml (horizon 3, discount 0.9, SLSQP, static Jacobian),
# with the strain limit det F <= 1.4 (not reached by this target).
# Measured, seed 1 (plugins/mpc/tests/mpc_pipeline_outcome_test.cpp, MpcSurfaceBending.*):
#   mpc       65 steps, loss 7.11e-5 -> 9.0e-10 m^2 (99.9987 % reduction), true marker RMSE
#             13.6 um, world max det F 1.353 (model 1.237), tracking_error_mean 8.8e-5 m
#   adaptive  80 steps, loss -> 4.5e-9 m^2 (99.994 %), true RMSE 42 um, world det F 1.347,
#             tracking_error_mean 9.0e-5 m
#
#   softafford run configs/paper/surface_bending_mpc.yaml
#   softafford run configs/paper/surface_bending_mpc.yaml --set controller.use=adaptive
name: surface_bending_mpc
seed: 1
dt: 0.01
max_steps: 600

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
  density: 10.0                                       # 0.1 kg, as the plant
  gravity: [0.0, 0.0, -9.8]
  settle: true
  bending: {stiffness: 0.5}                           # J, the authors' weight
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
    gravity: [0.0, 0.0, -9.8]
    settle: true
    bending: {stiffness: 0.6}
    dt: 0.002                                         # 5 substeps per control period
    step: {solver: newton, iterations: 20, tolerance: 1.0e-9}
  damping: 0.1                                        # 1/s
  grasp_radius: 0.0051                                # node under the contact + 2 edge neighbours
  noise_sigma: 1.0e-5                                 # m, motion-capture noise

contacts: [113, 117]
markers: [44, 54, 88, 98]

features:
  - plugin: multi_point
    targets: [0.000987, 0.041415, 0.003671, 0.099352, 0.040533, -0.003130,
              -0.001020, 0.081708, 0.008690, 0.101478, 0.080822, -0.005733]

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)
  strain_limit: {measure: area_ratio, min: 0.0, max: 1.4}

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
