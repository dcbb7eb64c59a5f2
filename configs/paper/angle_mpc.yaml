# Angle control (paper Fig. 10, experiment 3; setup.md "Angle control") under the MPC: the
# angle at marker 30 between the legs to markers 67 and 103 is opened until its cosine is 0.78
# (from 0.862), both leg lengths kept at their initial values (weight 1e3, the cosine 1),
# from contacts 66 (left edge) and 115 (top edge). Model, plant, limits (det F <= 1.4 on the
# model) as in pretension_mpc.yaml.
#
# Tuning: horizon 3, discount 0.9, SLSQP, static Jacobian, no half-spaces. The stop bound on
# the cosine, 1e-3, is about five times what the 10 um marker noise makes of it on 8 cm legs.
#
# Measured (seed 1): achieved in 67 steps, true final errors 2.6e-4 (cosine), 0.005 and
# 0.016 mm (legs), the plant's largest det F 1.347 (the model's bound did not bind), mean
# control time 1.4 ms.
#
#   softafford run configs/paper/angle_mpc.yaml
name: angle_mpc
seed: 1
dt: 0.01
max_steps: 1500

stop:
  # Cosine within 1e-3 of 0.78, both legs within 0.1 mm of their initial lengths.
  feature_error_below: [1.0e-3, 1.0e-4, 1.0e-4]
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

contacts: [66, 115]
markers: [30, 67, 103]

features:
  - plugin: angle
    markers: [0, 1, 2]                                # vertex marker 30, legs to 67 and 103
    form: cosine
    target: 0.78
    keep_lengths: true                                # both legs kept at their lengths
    weights: [1.0]                                    # the cosine; each length 1e3
    length_weight: 1.0e3

controller:
  plugin: mpc
  horizon: 3
  discount: 0.9
  algorithm: LD_SLSQP
  jacobian: static

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)
  strain_limit: {measure: area_ratio, min: 0.0, max: 1.4}   # det F of every triangle

output:
  frames_every: 0
  log: true
