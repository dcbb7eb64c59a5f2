# Every pipeline under configs/ validates, and runs up to 20 steps without a configuration
# error or a runtime fault, its summary agreeing with its exit status (smoke_run.sh). Full
# runs with their outcome figures asserted: pipeline_outcome_test.cpp (configs.run.*).
file(GLOB_RECURSE pipeline_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/configs/*.yaml")
foreach(file ${pipeline_files})
  file(RELATIVE_PATH name "${PROJECT_SOURCE_DIR}/configs" "${file}")
  string(REPLACE "/" "." name "${name}")
  add_test(NAME configs.validate.${name} COMMAND softafford validate "${file}")
  add_test(NAME configs.smoke.${name}
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/smoke_run.sh" $<TARGET_FILE:softafford> "${file}")
  set_tests_properties(configs.smoke.${name} PROPERTIES TIMEOUT 300)
endforeach()

# Pipelines with a model: `softafford check-model` passes (J vs FD <= 1e-5, VJP <= 1e-8) and
# check.json carries the documented keys.
foreach(file ${pipeline_files})
  file(STRINGS "${file}" model_line REGEX "^model:")
  if(model_line)
    file(RELATIVE_PATH name "${PROJECT_SOURCE_DIR}/configs" "${file}")
    string(REPLACE "/" "." name "${name}")
    add_test(NAME configs.check_model.${name}
             COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check_model.sh" $<TARGET_FILE:softafford> "${file}")
    set_tests_properties(configs.check_model.${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()

# PD vs FEM on the shipped liver through `check-model --against fem` (paper Fig. 6a), the
# bounds near the measured agreement (tests/fem/pd_comparison_test.cpp has both FEM laws):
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
include(GoogleTest)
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
gtest_discover_tests(pipeline_outcome_test TEST_PREFIX "configs.run." PROPERTIES TIMEOUT 900)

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
