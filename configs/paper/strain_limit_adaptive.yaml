# Strain limit, the adaptive side (paper Fig. 8, setup.md "Pre-tension and the strain limit";
# issue 10, experiment 2): contacts {55, 98}, markers {93, 105}, distance x1.10 with both
# markers kept on their initial line, strain limit det F (area ratio) <= 1.4. The model-free
# `adaptive` baseline has no strain model and ignores the limit: the world's largest area ratio
# (summary.json max_strain, the plant's true strain) goes above 1.4 on the way to the target.
# (The MPC side of the experiment keeps it below; that needs a model.)
#
# The pipeline has no `model:`: the adaptive controller never reads one, and the contacts
# and markers are node numbers of the world's index_mesh (the authors' 121-node grid).
# Plant: as configs/paper/pretension_jt.yaml (441 nodes, E = 1.2e4 Pa, 0.1 kg, 10 um noise).
#
#   softafford run configs/paper/strain_limit_adaptive.yaml
name: strain_limit_adaptive
seed: 1
dt: 0.01
max_steps: 1500

stop:
  # Distance within 0.1 mm of its target, both markers within 0.1 mm of their line.
  feature_error_below: [1.0e-4, 1.0e-4, 1.0e-4]
  hold_steps: 5

world:
  plugin: sim_tissue
  model:
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.005}
    fixed: {plane: {point: [0.0, 0.0], normal: [0.0, 1.0], tolerance: 1.0e-6}}
    youngs_modulus: 1.2e4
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

limits:
  max_action_norm: 2.0e-4                             # m per contact per step (0.02 m/s)
  strain_limit: {measure: area_ratio, min: 0.0, max: 1.4}

controller:
  plugin: adaptive
  # gain 3 instead of the default 1: this task's line-deviation mode is slow (the loop's
  # eigenvalues spread by 150-300, see pretension_jt.yaml); measured on seed 1: gain 1 achieves
  # it in 1375 steps, 3 in 533, 10 (setup.md) in 453, all above 1.4 (1.737, 1.738, 1.725).
  gain: 3.0
  initial_estimate: probe                             # J_hat measured in the first 8 steps

output:
  frames_every: 0
  log: true
