# merge_keys.yaml with an invalid Poisson ratio in the anchored map: the error of the merged
# copy (world.model) is located there too.
name: pretension_merge_keys_bad
seed: 1
dt: 0.01
max_steps: 1500

stop:
  feature_error_below: [1.0e-4, 1.0e-4, 1.0e-4]
  hold_steps: 5

model: &sheet
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.7
  density: 1000.0
  step: {solver: local_global, iterations: 10}

world:
  plugin: sim_tissue
  model:
    <<: *sheet
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.005}
    fixed: {plane: {point: [0.0, 0.0], normal: [0.0, 1.0], tolerance: 1.0e-6}}
    youngs_modulus: 1.2e4
    density: 10.0
    dt: 0.002
    step: {solver: newton, iterations: 20, tolerance: 1.0e-9}
  damping: 0.1
  grasp_radius: 0.0051
  noise_sigma: 1.0e-5
  index_mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}

contacts: [55, 98]
markers: [93, 105]

features:
  - plugin: distance
    markers: [0, 1]
    target_factor: 1.10
    line_deviation: true
    weights: [10.0]
    line_weight: 1.0

controller:
  plugin: jacobian_transpose
  gain: 500.0
  jacobian: static

limits:
  max_action_norm: 2.0e-4

output:
  frames_every: 0
  log: true
