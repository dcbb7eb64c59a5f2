# Liver retraction (paper Fig. 9, experiment 5) under the MPC with det F (volume ratio) <= 1.4:
# the scene of liver_retraction_jt.yaml (tetrahedral liver, base fixed, tool node 1290, the
# control point 1306 to be moved by [-0.04, 0.06, 0.01] m), with `controller: mpc` and the
# strain limit in `limits:`. Negative control: jacobian_transpose on the same scene reaches a
# volume ratio of 1.99 on this plant (2.23 on the former one; liver_retraction_jt.yaml).
#
# Tuning: horizon 3, discount 0.9, SLSQP, static Jacobian (Hessian-preconditioned as in the
# jt pipeline), a_max 1 mm per step. max_steps 100: the run has reached its plateau by step
# 70, and each step solves the 2431-node plant to equilibrium (about 0.6 s), so the test stays
# short.
#
# Measured (seed 1): the paper's "within 1 mm" is NOT reached. The strain is measured on the
# MODEL (nu 0.3, more compressible than the plant's nu 0.45): its tets next to the single
# pulled node reach det F 1.4 after about 60 steps, with the control point still 4 cm from its
# target, and the linearised bound stops the tool there (23 of 100 steps were infeasible
# starts, the model's det F overshooting to 1.45 at most by the linearisation). After 100
# steps: loss 9.0e-4 (from 2.65e-3), marker RMSE 42.4 mm, the plant's largest det F 1.379 (never
# above 1.4).
#
# Why (measured, seed 1): the target is NOT reachable under the plant's det F <= 1.4 with the
# paper's set-up, so this shortfall is the limit's, not the controller's:
# - one tool node has 3 degrees of freedom for the 3 coordinates of the target, so the
#   quasi-static plant's state at the target is (locally) unique: liver_retraction_jt.yaml
#   reaches it (RMSE 0.37 mm) with the plant's det F at 1.99; along its path the plant's
#   det F crosses 1.4 at 40.1 mm from the target (step 56 of 169);
# - other single tool nodes, jacobian_transpose: 1273 (further behind the control point,
#   pushing) reaches the target with det F 2.26 (1.4 passed at 39.4 mm); 1304 (ahead of it,
#   pulling) 2.68 at 18.7 mm (1.4 passed at 52.9 mm);
# - a tool grasping a patch (world grasp_radius 0.015: plant nodes 2411-2413, 2429, 2430):
#   jacobian_transpose reaches the target with det F 1.954, hardly lower;
# - five independent tool nodes {1290, 1289, 1291, 1307, 1308} under this MPC: 18.4 mm after
#   200 steps, but the plant's det F reached 1.444 (single grasped nodes concentrate strain);
#   the same without the limit: 0.26 mm with det F 4.68;
# - a model with the plant's own mesh and material (the strain gap removed): closest 35.6 mm,
#   but with the plant at 1.50 (the model's 10-iteration dynamic step lags the plant's
#   equilibrium); 40.6 mm with 1.34 after 150 steps.
# The closest approach under det F <= 1.4 is about 40 mm; this pipeline's 42.4 mm at det F
# 1.379 is within 2.3 mm of it.
# Where the strain sits (session 9, the plant's per-tet det F from `output.frames_every`):
# at the end of liver_retraction_jt.yaml 12 of 11520 tets are above 1.4, and the worst ones
# all have the grasped node as a vertex (the tool has moved 11 cm, the tet's other nodes lag
# by 7-11 cm): the strain of a point load, which no controller can avoid. Spreading the load
# does not bring the task under 1.4 either (jacobian_transpose, plant det F at the target):
# - the tool on the control point itself (contacts [1306], so it moves only the 7.3 cm of the
#   target): 1.746 with one grasped node, 1.666 with grasp_radius 0.015 (5 nodes);
# - a rigid surface patch around 1290, grasp_radius 0.03 (16 nodes) / 0.05 (33 nodes, the
#   control point inside it, so the patch carries it): 1.454 / 1.413; with the 5 cm patch the
#   largest volume ratios are at the patch's rim (1.41) and at the edge of the fixed base
#   (1.35: shearing a 17.6 cm tall body by 7 cm against its clamped base).
#
#   softafford run configs/liver/liver_retraction_mpc.yaml
name: liver_retraction_mpc
seed: 1
dt: 0.01
max_steps: 100

stop:
  feature_error_below: [5.0e-4]     # each coordinate of the control point within 0.5 mm
  hold_steps: 3

model:
  plugin: pd
  mesh: {file: ../meshes/liver.msh}
  fixed: {box: {min: [-1.0, -1.0, -1.0], max: [1.0, 1.0, 0.005]}}   # the flat base, z <= 5 mm
  youngs_modulus: 3000.0            # Pa, the SOFA liver scene's value
  poisson_ratio: 0.3
  density: 1000.0
  jacobian: {preconditioner: hessian}  # kept Hessian factor: 16 vs 35 ms per control step

# The "real" liver differs from the model where a displacement-driven task can see it (E
# alone cancels when only displacements are prescribed): a finer, differently split mesh of
# the same shape (configs/meshes/liver_fine.msh: twice the layers through the thickness, made
# by `scripts/make-liver-mesh --cells 16 10 12`; 2431 nodes, 11520 tets, every node of the
# model mesh is one of its nodes, so the tool and the marker sit on plant nodes) and a nearly
# incompressible material (nu 0.45 against the model's 0.3). Measured, seed 1: 170 steps,
# RMSE 0.21 mm, max volume ratio 1.99 (the old plant, same mesh with E 3600 / nu 0.35: 147
# steps, 0.08 mm, 2.23; nu 0.45 alone: 148 steps, 0.15 mm; the finer mesh alone: 168 steps,
# 0.19 mm).
world:
  plugin: sim_tissue
  dynamics: quasi_static
  grasp_radius: 0.001               # the tool holds the single node under it
  model:
    plugin: pd
    mesh: {file: ../meshes/liver_fine.msh}
    fixed: {box: {min: [-1.0, -1.0, -1.0], max: [1.0, 1.0, 0.005]}}
    youngs_modulus: 3600.0
    poisson_ratio: 0.45
    density: 1000.0
    static: {tolerance: 1.0e-8}     # m per Newton iteration; 10 nm, far below the task's 0.5 mm

contacts: [1290]                    # superior-anterior surface of the right lobe
markers: [1306]                     # the control point, 2.3 cm from the tool

features:
  - plugin: multi_point
    offsets: [-0.04, 0.06, 0.01]    # m, target displacement of the control point

controller:
  plugin: mpc
  horizon: 3
  discount: 0.9
  algorithm: LD_SLSQP
  jacobian: static

limits:
  max_action_norm: 1.0e-3           # m per contact per step (0.1 m/s)
  strain_limit: {measure: area_ratio, min: 0.0, max: 1.4}   # det F (volume ratio) of every tet
