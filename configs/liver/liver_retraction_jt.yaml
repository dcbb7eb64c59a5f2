# Liver retraction (paper Fig. 9): a tetrahedral liver with its base fixed, one tool node
# pushed, a control point brought to [-0.04, 0.06, 0.01] m from where it starts.
# Mesh: configs/meshes/liver.msh, made by scripts/make-liver-mesh (1309 nodes, 5760 tets,
# 0.376 x 0.245 x 0.176 m). Check the model against FEM on it (paper Fig. 6a):
#   softafford check-model configs/liver/liver_retraction_jt.yaml --against fem
name: liver_retraction_jt
seed: 1
dt: 0.01
max_steps: 1500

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
  plugin: jacobian_transpose
  gain: 300.0                       # 1/s
  jacobian: static

limits:
  max_action_norm: 1.0e-3           # m per contact per step (0.1 m/s)
