# Affordance ranking and its validation (paper Secs. III-C, IV-C4, Fig. 12; setup.md
# "Candidate contacts for affordance"): the authors' 27 boundary candidates of the 121-node
# model, each with its outward half-plane and a smaller inward ball (the paper: "inward
# actions were limited in magnitude"), pairs closer than 0.02 m skipped; the task stretches
# the distance between the markers 92 and 104 by 1.05 with both kept on their line. The
# `minkowski` metric scores Delta L_m (eq. 26) exactly by support functions.
#
#   softafford affordance configs/paper/affordance_92_104.yaml        # rank the 325 pairs
#   softafford run configs/paper/affordance_92_104.yaml               # contacts: auto: the best
#   softafford sweep configs/paper/affordance_92_104.yaml --jobs 2    # Fig. 12: every pair
#
# Model as in pretension_mpc.yaml. The plant is sim_tissue on the model's own 121-node mesh
# (stiffer, light, no marker noise) rather than pretension_mpc's 441-node one: a run then
# takes seconds instead of minutes, so that the 325-run sweep is tractable (measured on the
# fine plant for 83/93: the best pair 113/115 had not finished in 600 steps, 3.5 min).
# The mpc plans within each contact's half-plane (affordance.enforce_action_sets; widened to
# contain the inward ball), the safety filter projects onto the exact set. Done when the
# distance and both line errors are below 0.05 mm (the issue's criterion; the authors stopped
# at loss < 2e-7), or after max_steps.
name: affordance_92_104
seed: 1
dt: 0.01
max_steps: 400

stop:
  feature_error_below: [5.0e-5, 5.0e-5, 5.0e-5]
  hold_steps: 3

model:
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]          # bottom row (y = 0)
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
markers: [92, 104]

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
  contacts_per_combination: 2
  min_distance: 0.02                                  # m (tool collision)
  jacobian: superposition                             # the paper's; `exact` holds both
  enforce_action_sets: true
  candidates:
    - nodes: [11, 22, 33, 44, 55, 66, 77, 88, 99]            # left edge: x <= 0
      action_set: half_ball
      inward_radius: 5.0e-5
    - nodes: [21, 32, 43, 54, 65, 76, 87, 98, 109]           # right edge: x >= 0
      action_set: half_ball
      inward_radius: 5.0e-5
    - nodes: [111, 112, 113, 114, 115, 116, 117, 118, 119]   # top edge: y >= 0
      action_set: half_ball
      inward_radius: 5.0e-5
