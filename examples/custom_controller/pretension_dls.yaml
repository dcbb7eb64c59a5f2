# The pre-tension task of configs/paper/pretension_jt.yaml (stretch the distance between
# markers 93 and 105 by 10 % while both stay on their initial line), with the same model,
# plant, noise, seed and stop criterion, driven by the out-of-tree `damped_least_squares`
# controller instead of jacobian_transpose. Measured (seed 1): achieved in 133 steps (seeds 2,
# 3: 133, 133), final loss 2.2e-10; jacobian_transpose needs 387. The Gauss-Newton step is far
# longer than the limit almost every step, so the action-norm limit sets the pace (gain 0.5
# gives the same run); damping 0.001-0.02 gives 131-138 steps, 0.1 198, 1.0 1028 (towards
# gradient descent, which this task's conditioning makes slow).
# Build the plugin first (see CMakeLists.txt), then
#   softafford run examples/custom_controller/pretension_dls.yaml --plugin-path <build dir>
name: pretension_dls
seed: 1
dt: 0.01
max_steps: 1500

stop:
  # Distance within 0.1 mm of its target, both markers within 0.1 mm of their line.
  feature_error_below: [1.0e-4, 1.0e-4, 1.0e-4]
  hold_steps: 5

# The controller's model: the authors' 121-node PD sheet, bottom row fixed.
model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
  density: 1000.0
  step: {solver: local_global, iterations: 10, fixed_budget: true}

# The plant: twice as fine, stiffer, light, dynamic, with 10 um marker noise.
world:
  plugin: sim_tissue
  model:
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.005}
    fixed: {plane: {point: [0.0, 0.0], normal: [0.0, 1.0], tolerance: 1.0e-6}}
    youngs_modulus: 1.2e4
    poisson_ratio: 0.4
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
  plugin: damped_least_squares    # from the example's build folder (--plugin-path)
  damping: 0.01                   # lambda (distance features: J_k is m/m, lambda is unitless)
  gain: 1.0                       # the whole damped Gauss-Newton step each control step

limits:
  max_action_norm: 2.0e-4         # m per contact per step, as pretension_jt (2 cm/s)

output:
  frames_every: 0
  log: true
