# Strain limit (paper Fig. 8, experiment 2): the pre-tension of pretension_mpc.yaml (distance
# x1.10 with line deviation, markers 93 and 105) from contacts {55, 98}, under the MPC with
# det F <= 1.4 (limits.strain_limit). Same model and plant as pretension_jt.yaml.
#
# The MPC measures strain on the MODEL (121 nodes; plugins/mpc/README.md). The plant's mesh is
# twice as fine and concentrates more strain next to the grasped nodes, so a bound of 1.4 on
# the model lets the plant's largest det F reach 1.77 (pretension_mpc.yaml). strain_margin
# 0.185 keeps the model's det F <= 1.215, which keeps the plant's <= 1.4. Measured (seed 1)
# for {55, 98} with margins 0.15 / 0.17 / 0.18 / 0.185 / 0.19 / 0.2: plant max 1.488 / 1.422 /
# 1.388 / 1.375 / 1.363 / 1.329; the margin is chosen in the middle of the passing ones.
#
# Tuning: horizon 3, discount 0.9, SLSQP, static Jacobian, no half-spaces (as pretension_mpc).
# max_steps 400: the {55, 98} run reaches its plateau by step 200.
#
# Measured (seed 1): the limit stops the task: not achieved after 400 steps, true final
# errors 0.46 mm (distance), 1.01 and 0.94 mm (line), loss 2.0e-6 (from 1.0e-5), the plant's
# det F at the limit (largest 1.3746 over the run, above 1.37 from step 200 on). Without the
# limit the same task reaches det F 1.88 (pretension_mpc.yaml's notes).
#
#   softafford run configs/paper/strain_limit_55_98_mpc.yaml
name: strain_limit_55_98_mpc
seed: 1
dt: 0.01
max_steps: 400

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
  plugin: mpc
  horizon: 3
  discount: 0.9
  algorithm: LD_SLSQP
  jacobian: static
  strain_margin: 0.185                                # the model's det F kept <= 1.215 (see above)

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)
  strain_limit: {measure: area_ratio, min: 0.0, max: 1.4}   # det F of every triangle

output:
  frames_every: 0
  log: true
