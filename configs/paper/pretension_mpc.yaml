# 2D pre-tension (paper Sec. IV-B4, experiment 1; setup.md "Pre-tension"), driven by the MPC
# (plugins/mpc, paper eqs. 6-8) with the authors' strain limit det F <= 1.4. Task: stretch the
# distance between markers 93 and 105 by 10 % while both stay on the line through their
# initial positions. Model and plant as in pretension_jt.yaml (the 121-node PD sheet; the
# sim_tissue plant on a grid twice as fine, stiffer, light, with 10 um marker noise); the only
# changes are `controller:` and the strain limit in `limits:`.
#
# Tuning: horizon 3, discount 0.9, SLSQP, static Jacobian; the weights of pretension_jt (the
# MPC's Gauss-Newton scaling makes it insensitive to them). No half-spaces: with setup.md's
# outward half-planes (x <= 0 at node 55, x >= 0 at node 98) the tools cannot move back
# inward once the pair has rotated, and the run stalls 0.3 mm off the line (measured: 1500
# steps, not achieved).
#
# Measured (seed 1): achieved in 251 steps (jacobian_transpose: 387), true final errors
# 0.007 mm (distance), 0.035 and 0.040 mm (line), mean control time 0.63 ms (1.25 ms with the
# PD-matrix Jacobian). The strain limit
# is enforced on the MODEL (its det F stays <= 1.4 by the linearised bound, 1.40 at most); the
# plant's finer mesh concentrates more strain next to the grasped nodes, and its largest
# det F reaches 1.772 (without the limit 1.879 in 224 steps; jacobian_transpose 1.874). A
# limit that holds on the plant needs the margin of strain_limit_55_98_mpc.yaml, with which
# this task stops short (the paper's Fig. 8 finding).
#
#   softafford run configs/paper/pretension_mpc.yaml
name: pretension_mpc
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
  # The MPC's static Jacobian by PCG preconditioned with the kept Hessian factor (1-3
  # iterations) instead of the PD matrix (about 25): 0.14 vs 0.45 ms of a 0.8-1.5 ms control
  # tick (docs/performance.md), the same Jacobian to the solve's tolerance.
  jacobian: {preconditioner: hessian}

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

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)
  strain_limit: {measure: area_ratio, min: 0.0, max: 1.4}   # det F of every triangle

output:
  frames_every: 0
  log: true
