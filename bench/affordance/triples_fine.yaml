# All triples of 60 candidates on a finer mesh (issue 11's Performance): the 60 free boundary
# nodes of a 0.105 m x 0.1 m sheet of 22 x 21 nodes (462, spacing 5 mm; the bottom row
# fixed), C(60, 3) = 34220 triples before the 0.02 m filter (affordance_bench).
name: triples_fine
seed: 1
dt: 0.01
max_steps: 400

stop:
  feature_error_below: [5.0e-5, 5.0e-5, 5.0e-5]
  hold_steps: 3

model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.105, 0.1], spacing: 0.005}   # 22 x 21 = 462 nodes
  fixed: {plane: {point: [0.0, 0.0], normal: [0.0, 1.0], tolerance: 1.0e-6}}
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
  density: 1000.0
  step: {solver: local_global, iterations: 10, fixed_budget: true}

world:
  plugin: sim_tissue
  model:
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
    fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    youngs_modulus: 1.2e4                             # plant differs from the model
    poisson_ratio: 0.4
    density: 10.0
    dt: 0.005
    step: {solver: newton, iterations: 20, tolerance: 1.0e-9}
  damping: 0.1

contacts: auto
markers: [{position: [0.06, 0.07]}, {position: [0.05, 0.08]}]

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
  max_action_norm: 2.0e-4                             # m per contact per step

affordance:
  metric: {plugin: minkowski}
  contacts_per_combination: 3
  min_distance: 0.02                                  # m (tool collision)
  jacobian: superposition                             # the paper's; `exact` holds both
  enforce_action_sets: true
  max_combinations: 40000
  candidates:                                         # the 60 free boundary nodes
    - {boundary: {every: 1}, action_set: half_ball, inward_radius: 5.0e-5}

