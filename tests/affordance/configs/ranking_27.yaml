# The authors' 27 candidates (setup.md "Candidate contacts for affordance") on the 121-node
# model, the markers (83, 93) stretched by 1.05, scored with the test metric (the first-order
# ball bound of tests/runtime/plugins/test_affordance.cpp).
name: ranking_27
dt: 0.01
max_steps: 30
stop: {feature_error_below: [5.0e-5, 5.0e-5, 5.0e-5]}
model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
world:
  plugin: sim_tissue
  model:
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
    fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    youngs_modulus: 1.0e4
    poisson_ratio: 0.4
contacts: [55, 98]
markers: [83, 93]
features:
  - plugin: distance
    target_factor: 1.05
    line_deviation: true
controller: {plugin: jacobian_transpose, gain: 500.0}
limits: {max_action_norm: 2.0e-4}
affordance:
  metric: {plugin: test_affordance}
  contacts_per_combination: 2
  min_distance: 0.02
  candidates:
    - nodes: [11, 22, 33, 44, 55, 66, 77, 88, 99]           # left edge: x <= 0
      action_set: half_ball
      inward_radius: 5.0e-5
    - nodes: [21, 32, 43, 54, 65, 76, 87, 98, 109]          # right edge: x >= 0
      action_set: half_ball
      inward_radius: 5.0e-5
    - nodes: [111, 112, 113, 114, 115, 116, 117, 118, 119]  # top edge: y >= 0
      action_set: half_ball
      inward_radius: 5.0e-5
