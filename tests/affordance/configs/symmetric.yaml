# Mirror-symmetric about the diagonal y = x: the mesh (every cell split along its
# bottom-left to top-right diagonal), the fixed nodes (bottom row and left column), the
# markers 92 (0.04, 0.08) and 52 (0.08, 0.04), whose distance is stretched by 1.05, and the
# candidates (every free boundary node: the right column and the top row, outward half-balls
# from the mesh's boundary normals). The mirror of node 11 r + c is node 11 c + r.
name: symmetric
dt: 0.01
max_steps: 30
stop: {feature_error_below: [5.0e-5]}
model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 22, 33, 44, 55, 66, 77, 88, 99, 110]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
world:
  plugin: sim_tissue
  model:
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
    fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 22, 33, 44, 55, 66, 77, 88, 99, 110]
    youngs_modulus: 1.0e4
    poisson_ratio: 0.4
contacts: auto
markers: [92, 52]
features:
  - plugin: distance
    target_factor: 1.05
controller: {plugin: jacobian_transpose, gain: 500.0}
limits: {max_action_norm: 2.0e-4}
affordance:
  metric: {plugin: test_affordance}
  contacts_per_combination: 2
  min_distance: 0.02
  jacobian: exact
  candidates:
    - {boundary: {every: 1}, action_set: half_ball}
