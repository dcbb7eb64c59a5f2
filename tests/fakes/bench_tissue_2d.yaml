# The phantom behind the fake bench of configs/hardware/pretension_bench.yaml: a sim_tissue
# world (tests/fakes/bench_tissue.hpp steps it from the fake arms' poses and streams its markers
# through the fake QTM). 0.13 x 0.13 m sheet in 2D on a grid twice as fine
# as the controller's model, another material (E 6 kPa, nu 0.45 vs 5 kPa, 0.4), quasi-static
# (a slow manipulation), 10 um marker noise. Bottom edge (y = 0) clamped.
plugin: sim_tissue
model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.13, 0.13], spacing: 0.0065}
  fixed: {plane: {point: [0.0, 0.0], normal: [0.0, 1.0], tolerance: 1.0e-6}}
  youngs_modulus: 6.0e3
  poisson_ratio: 0.45
  density: 10.0
  step: {solver: newton, iterations: 20, tolerance: 1.0e-9}
dynamics: quasi_static
grasp_radius: 0.0066                                  # node under the contact + 2 edge neighbours
noise_sigma: 1.0e-5
