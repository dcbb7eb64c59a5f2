# Stretch the quadrilateral of four markers on the 2D sheet to 1.05 times its area, with the
# out-of-tree `polygon_area` feature. Build the plugin first (see CMakeLists.txt), then
#   softafford run examples/custom_feature/polygon_area.yaml --plugin-path <example build dir>
name: custom_feature_polygon_area
seed: 1
dt: 0.01
max_steps: 300

stop:
  loss_below: 1.0e-7           # 1/2 w dA^2 with w = 1e6: area error below ~4.5e-7 m^2 (0.04 %)
  hold_steps: 3

# The controller's model: the authors' 121-node 0.1 m sheet, bottom row fixed (setup.md).
model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: {box: {min: [-0.001, -0.001], max: [0.101, 0.001]}}
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
  density: 1000.0

# The simulated tissue that is actually manipulated: a finer mesh.
world:
  plugin: sim_tissue
  dynamics: quasi_static
  model:
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.005}
    fixed: {box: {min: [-0.001, -0.001], max: [0.101, 0.001]}}
    youngs_modulus: 1.0e4
    poisson_ratio: 0.4
    density: 1000.0

contacts: [99, 109]            # left and right edges, row 9 (y = 0.09 m)
markers: [69, 73, 106, 102]    # (0.03, 0.06) (0.07, 0.06) (0.07, 0.09) (0.03, 0.09), counter-clockwise

features:
  - plugin: polygon_area       # from the example's build folder (--plugin-path)
    markers: [0, 1, 2, 3]      # positions in `markers:` above, in polygon order
    target_factor: 1.05        # 1.2e-3 m^2 -> 1.26e-3 m^2
    weights: 1.0e6             # areas are ~1e-3 m^2: scale the error up in the loss

controller:
  plugin: jacobian_transpose
  gain: 1.0
  jacobian: static

limits:
  max_speed: 0.02              # m/s per contact: 2e-4 m per step at dt 0.01

output:
  log: true
  frames_every: 0
