# A user's own tetrahedral mesh read from a Gmsh file (block.msh: 0.06 x 0.04 x 0.03 m, 80
# nodes, 216 tets, written by the tests), with the pd plugin's defaults: step() by 10
# local/global iterations to 1e-6 m, solveStatic() by Newton to 1e-10 m. `softafford
# check-model` must pass on it without any override (tests/runtime/check_model_cli_test.cpp).
name: gmsh_block_pd_defaults
seed: 3
dt: 0.01
max_steps: 50
stop:
  feature_error_below: [2.0e-4]
model:
  plugin: pd
  mesh: {file: block.msh}
  fixed: {box: {min: [-1.0, -1.0, -1.0], max: [1.0, 1.0, 0.0005]}}   # the base, z = 0
world:
  plugin: sim_tissue
  dynamics: quasi_static
  grasp_radius: 0.001
  model:
    plugin: pd
    mesh: {file: block.msh}
    fixed: {box: {min: [-1.0, -1.0, -1.0], max: [1.0, 1.0, 0.0005]}}
    youngs_modulus: 1.2e4
contacts: [68]                       # top face, (0.045, 0.0133, 0.03) m
markers: [71]                        # top face, (0.015, 0.0267, 0.03) m
features:
  - plugin: multi_point
    offsets: [0.002, 0.0, 0.0]
controller:
  plugin: jacobian_transpose
  gain: 300.0
  jacobian: static
limits:                              # per step: min(5e-4, 0.02 m/s * dt) = 2e-4 m
  max_action_norm: 5.0e-4
  max_speed: 0.02
