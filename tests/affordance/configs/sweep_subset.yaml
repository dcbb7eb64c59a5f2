# The validation sweep on a small subset (CI): six candidates of setup.md's 27 (two per
# edge), the markers (83, 93) stretched by 1.05 with both kept on their line, the mpc with
# every candidate's outward half-plane and inward ball (affordance.enforce_action_sets), on
# the sim_tissue plant of pretension_mpc.yaml (coarser: the model's mesh, for speed).
# C(6, 2) = 15 combinations, none closer than 0.02 m.
name: sweep_subset
seed: 1
dt: 0.01
max_steps: 400
stop:
  feature_error_below: [5.0e-5, 5.0e-5, 5.0e-5]   # 0.05 mm distance and line errors
  hold_steps: 3
model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
  step: {solver: local_global, iterations: 10, fixed_budget: true}
world:
  plugin: sim_tissue
  model:
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
    fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    youngs_modulus: 1.2e4
    poisson_ratio: 0.4
    density: 10.0
    dt: 0.005
    step: {solver: newton, iterations: 20, tolerance: 1.0e-9}
  damping: 0.1
contacts: auto
markers: [83, 93]
features:
  - plugin: distance
    markers: [0, 1]
    target_factor: 1.05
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
  max_action_norm: 2.0e-4
affordance:
  metric: {plugin: test_affordance}
  contacts_per_combination: 2
  min_distance: 0.02
  enforce_action_sets: true
  candidates:
    - {nodes: [44, 77], action_set: half_ball, inward_radius: 5.0e-5}
    - {nodes: [54, 87], action_set: half_ball, inward_radius: 5.0e-5}
    - {nodes: [113, 117], action_set: half_ball, inward_radius: 5.0e-5}
