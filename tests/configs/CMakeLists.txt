# Every pipeline under configs/ validates, and runs up to 20 steps without a configuration
# error or a runtime fault, its summary agreeing with its exit status (smoke_run.sh). Full
# runs with their outcome figures asserted: pipeline_outcome_test.cpp (configs.run.*).
file(GLOB_RECURSE pipeline_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/configs/*.yaml")
foreach(file ${pipeline_files})
  file(RELATIVE_PATH name "${PROJECT_SOURCE_DIR}/configs" "${file}")
  string(REPLACE "/" "." name "${name}")
  add_test(NAME configs.validate.${name} COMMAND softafford validate "${file}")
  # configs/hardware/ needs its devices (mocap, arms): tests/fakes/bench_pipeline_test.cpp runs
  # those files against the loopback fakes, outcome asserted.
  if(name MATCHES "^hardware\\.")
    continue()
  endif()
  add_test(NAME configs.smoke.${name}
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/smoke_run.sh" $<TARGET_FILE:softafford> "${file}")
  set_tests_properties(configs.smoke.${name} PROPERTIES TIMEOUT 300)
endforeach()

# `softafford check-model` on every pipeline with a model, as configured, with its figures
# asserted: tests/runtime/check_model_cli_test.cpp (CheckModelCli.*).

# Every `softafford ...` command of README.md runs and succeeds (a wrong example fails).
add_test(NAME readme.examples
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(readme.examples PROPERTIES TIMEOUT 600)

# PD vs FEM on the shipped liver through `check-model --against fem` (paper Fig. 6a), the
# bounds near the measured agreement (plugins/fem/tests/pd_comparison_test.cpp: both FEM laws):
# - the tool node pushed by [0.025, 0, 0] m, no gravity: measured nmse_mean 3.8e-4, nmse_max
#   9.2e-3 (bounds 1e-3, 2.5e-2). E cancels in this case (a PD with E x10 gives the same);
# - gravity (0.1 m/s^2, a 1.5 mm sag) with the tool node held: E and density matter; measured
#   nmse_mean 9.8e-6, nmse_max 5.2e-5 (bounds 3e-5, 1.5e-4);
# - negative control: the same with PD's strain weight x10 (a PD-only key the fem reference
#   does not copy) must be far above the bound (measured 0.77).
set(liver_config "${PROJECT_SOURCE_DIR}/configs/liver/liver_retraction_jt.yaml")
set(liver_gravity --displacement 0,0,0 --set "model.gravity=[0.0, 0.0, -0.1]")
add_test(NAME configs.against_fem.liver
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/against_fem.sh" $<TARGET_FILE:softafford>
                 "${liver_config}" below 1e-3 2.5e-2)
add_test(NAME configs.against_fem.liver_gravity
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/against_fem.sh" $<TARGET_FILE:softafford>
                 "${liver_config}" below 3e-5 1.5e-4 ${liver_gravity})
add_test(NAME configs.against_fem.liver_gravity_stiff_pd_fails
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/against_fem.sh" $<TARGET_FILE:softafford>
                 "${liver_config}" above 3e-5 1.5e-4 ${liver_gravity}
                 --set "model.strain.stiffness=23077.0")
set_tests_properties(configs.against_fem.liver configs.against_fem.liver_gravity
                     configs.against_fem.liver_gravity_stiff_pd_fails PROPERTIES TIMEOUT 600)

# Full runs of the shipped pipelines with their outcome figures asserted (steps, the plant's
# true final features or marker RMSE, max strain; pipeline_outcome_test.cpp).
add_executable(pipeline_outcome_test pipeline_outcome_test.cpp
               "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
target_include_directories(pipeline_outcome_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(pipeline_outcome_test PRIVATE GTest::gtest_main yaml-cpp)
target_compile_definitions(pipeline_outcome_test PRIVATE
                           SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
                           PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(pipeline_outcome_test softafford)
# The liver run takes about 100 s alone on this 2-core host, 290 s beside the rest of the
# suite (its plant solves 2431 nodes to equilibrium each step); the sanitizer build is slower.
softafford_gtest_discover_tests(pipeline_outcome_test TEST_PREFIX "configs.run."
                                PROPERTIES TIMEOUT 900)

# VTK frames of a simulated run: frame 0 (before any action) and one per step.
add_test(NAME configs.frames.pretension
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/frames_run.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml")

# pd: a preconditioner for the local/global step (which has no linear solve to precondition)
# is an error at its location.
add_test(NAME configs.error.pd_step_preconditioner_needs_newton
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/expect_config_error.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml"
                 "--set #1:1:27: error: model.step.preconditioner (pd): preconditioner applies to solver: newton only"
                 --set model.step.preconditioner=hessian)

# Issue 16 (runtime half): the work a configuration implies is bounded, impossible models and
# pipelines that can never be achieved are configuration errors, every error is located.
set(pretension "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml")
set(liver "${PROJECT_SOURCE_DIR}/configs/liver/liver_retraction_jt.yaml")
set(expect_error "${CMAKE_CURRENT_SOURCE_DIR}/expect_config_error.sh")
function(softafford_config_error name config expected)
  add_test(NAME configs.error.${name}
           COMMAND "${expect_error}" $<TARGET_FILE:softafford> "${config}" "${expected}" ${ARGN})
  set_tests_properties(configs.error.${name} PROPERTIES TIMEOUT 60)
endfunction()
# 1001 x 1001 nodes: refused from size and spacing before the mesh is generated (was 139 s and
# 10 GB of validate), and the message names the key that raises the limit.
softafford_config_error(mesh_nodes_bounded "${pretension}"
  "--set #1:1:26: error: world.model.mesh.spacing: spacing 1e-04 on size [0.1, 0.1] gives 1002001 nodes and 2000000 triangles"
  --set world.model.mesh.spacing=0.0001)
softafford_config_error(mesh_nodes_limit_is_the_key "${pretension}"
  "gives 441 nodes and 800 triangles (about 0.0167 MB for the mesh alone, and a model on it needs many times that), over the limit max_nodes = 100; raise world.model.mesh.max_nodes to allow it"
  --set world.model.mesh.max_nodes=100)
softafford_config_error(mesh_elements_bounded "${pretension}"
  "over the limit max_elements = 799; raise world.model.mesh.max_elements to allow it"
  --set world.model.mesh.max_elements=799)
# dt: 10000 implied 5,000,000 world substeps per control period (the run never ended).
softafford_config_error(world_substeps_bounded "${pretension}"
  "pretension_jt.yaml:50:9: error: world.model.dt (sim_tissue): the control period dt = 10000 s over the world model's time step 0.002 s gives 5e+06 substeps per control period, over the limit of 10000 (raise max_substeps of the world"
  --set dt=10000)
# Values that make the PD step matrix impossible to factorise (validate exited 3).
softafford_config_error(pd_density_impossible "${pretension}"
  "--set #1:1:15: error: model.density (pd): this model's step matrix M/dt^2 + L cannot be factorised"
  --set model.density=1e-297)
softafford_config_error(pd_dt_impossible "${pretension}"
  "--set #1:1:10: error: model.dt (pd): this model's step matrix M/dt^2 + L cannot be factorised"
  --set model.dt=1e308)
softafford_config_error(pd_pipeline_dt_impossible "${pretension}"
  "--set #1:1:4: error: dt (pd): this model's step matrix M/dt^2 + L cannot be factorised (matrix is not positive definite"
  --set dt=1e308)
softafford_config_error(pd_mesh_scale_impossible "${liver}"
  "--set #1:1:18: error: model.mesh.scale (pd): this model's step matrix M/dt^2 + L cannot be factorised"
  --set model.mesh.scale=1e-10)
# No stop criterion: never achievable, unless the run says it is of fixed duration.
softafford_config_error(stop_criterion_required "${pretension}"
  "--set #1:1:6: error: stop (pipeline): no stop criterion: the run could never count as achieved"
  "--set" "stop={}")
softafford_config_error(stop_fixed_duration_alone "${pretension}"
  "--set #1:1:23: error: stop.fixed_duration (pipeline): fixed_duration: true runs all max_steps; it cannot be combined with a criterion"
  "--set" "stop={fixed_duration: true, loss_below: 1.0}")
# Contact errors at the list entry (were `<unknown>: error: contacts (pd): ...`).
softafford_config_error(contact_listed_twice "${pretension}"
  "--set #1:1:14: error: contacts[1] (pipeline): contact node 55, as contacts[0] does: it is listed twice"
  "--set" "contacts=[55,55]")
softafford_config_error(contact_is_fixed "${pretension}"
  "--set #1:1:14: error: contacts[1] (pipeline): contact node 5, a fixed node of the model"
  "--set" "contacts=[55,5]")

# Issue 15: the limits are the pipeline's (`limits:`); jacobian_transpose's former max_speed
# and the controller's former max_action_norm say where they went.
softafford_config_error(limits_max_speed_moved "${pretension}"
  "--set #1:1:12: error: controller.max_speed (jacobian_transpose): `max_speed` moved to the pipeline's `limits:` section (limits.max_speed)"
  --set controller.max_speed=0.02)
softafford_config_error(limits_max_action_norm_moved "${liver}"
  "--set #1:1:12: error: controller.max_action_norm (jacobian_transpose): `max_action_norm` moved to the pipeline's `limits:` section (limits.max_action_norm)"
  --set controller.max_action_norm=1.0e-3)

# `validate` (and `run`) check the stop criteria against the feature components: three
# bounds for the pre-tension's three components pass, two do not.
add_test(NAME configs.error.stop_bounds_per_feature_component
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/expect_config_error.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml"
                 "error: stop.feature_error_below (pipeline): expected 1 bound (for every component) or 3 (one per feature component), got 2"
                 --set "stop.feature_error_below=[1.0e-4, 1.0e-4]")

# The README's override with a mistaken key gets a suggestion (keys of list elements too).
add_test(NAME configs.error.override_in_a_list_element_suggests_the_key
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/expect_config_error.sh" $<TARGET_FILE:softafford>
                 "${PROJECT_SOURCE_DIR}/configs/paper/pretension_jt.yaml"
                 "features[0].factor (distance): unknown key 'factor'; did you mean 'target_factor'?"
                 --set "features[0].factor=1.05")
