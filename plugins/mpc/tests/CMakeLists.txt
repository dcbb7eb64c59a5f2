# Tests of the MPC library: closed-form references, binding bounds, gradients by finite
# differences, and the strain Jacobian composition on the PD model.
add_executable(softafford_mpc_test
  horizon_cost_test.cpp
  mpc_solver_test.cpp
  strain_rows_test.cpp)
target_link_libraries(softafford_mpc_test PRIVATE softafford_mpc_impl GTest::gtest_main)
softafford_gtest_discover_tests(softafford_mpc_test)

# On the PD model (the strain Jacobian the wiring will compute, one MPC step against the model).
add_executable(softafford_mpc_pd_test strain_jacobian_pd_test.cpp)
target_link_libraries(softafford_mpc_pd_test PRIVATE softafford_mpc_impl softafford_pd_impl
                      GTest::gtest_main)
softafford_gtest_discover_tests(softafford_mpc_pd_test)

# The `mpc` plugin loaded by name on the pd model with the distance feature (SoftAfford::testing).
add_executable(softafford_mpc_plugin_test mpc_controller_test.cpp)
target_link_libraries(softafford_mpc_plugin_test PRIVATE SoftAfford::testing GTest::gtest_main)
add_dependencies(softafford_mpc_plugin_test softafford_plugin_mpc softafford_plugin_pd
                 softafford_plugin_distance)
softafford_gtest_discover_tests(softafford_mpc_plugin_test TEST_PREFIX "mpc_plugin.")

# The MPC pipelines run through the CLI, outcome figures asserted (configs.run.mpc.*).
add_executable(mpc_pipeline_outcome_test mpc_pipeline_outcome_test.cpp
               "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
target_include_directories(mpc_pipeline_outcome_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(mpc_pipeline_outcome_test PRIVATE GTest::gtest_main yaml-cpp)
target_compile_definitions(mpc_pipeline_outcome_test PRIVATE
                           SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
                           PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(mpc_pipeline_outcome_test softafford softafford_plugin_mpc softafford_plugin_pd
                 softafford_plugin_sim_tissue softafford_plugin_distance softafford_plugin_angle
                 softafford_plugin_multi_point softafford_plugin_adaptive)
softafford_gtest_discover_tests(mpc_pipeline_outcome_test TEST_PREFIX "configs.run.mpc."
                                PROPERTIES TIMEOUT 900)

# Experiment 4: the multi-point pipelines under mpc and under adaptive, 5 seeds each, and
# softafford compare's Welch test of the tracking error (configs.run.multi_point.*).
add_executable(multi_point_comparison_test multi_point_comparison_test.cpp
               "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
target_include_directories(multi_point_comparison_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(multi_point_comparison_test PRIVATE GTest::gtest_main yaml-cpp)
target_compile_definitions(multi_point_comparison_test PRIVATE
                           SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
                           PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(multi_point_comparison_test softafford softafford_plugin_mpc softafford_plugin_pd
                 softafford_plugin_sim_tissue softafford_plugin_multi_point softafford_plugin_adaptive)
softafford_gtest_discover_tests(multi_point_comparison_test TEST_PREFIX "configs.run.multi_point."
                     PROPERTIES TIMEOUT 900)

# Every key of the `mpc` schema reaches the solver: the plugin's plan with the key set against
# MpcSolver's for the same hand-built problem, and against the default's (mpc_keys.*).
add_executable(softafford_mpc_keys_test mpc_keys_test.cpp)
target_link_libraries(softafford_mpc_keys_test PRIVATE softafford_mpc_impl SoftAfford::testing
                      GTest::gtest_main)
add_dependencies(softafford_mpc_keys_test softafford_plugin_mpc softafford_plugin_pd
                 softafford_plugin_distance)
softafford_gtest_discover_tests(softafford_mpc_keys_test TEST_PREFIX "mpc_keys.")
