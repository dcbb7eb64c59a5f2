# Tests of the MPC library: closed-form references, binding bounds, gradients by finite
# differences, and the strain Jacobian composition on the PD model.
include(GoogleTest)
add_executable(softafford_mpc_test
  horizon_cost_test.cpp
  mpc_solver_test.cpp
  strain_rows_test.cpp)
target_link_libraries(softafford_mpc_test PRIVATE softafford_mpc_impl GTest::gtest_main)
gtest_discover_tests(softafford_mpc_test)

# On the PD model (the strain Jacobian the wiring will compute, one MPC step against the model).
add_executable(softafford_mpc_pd_test strain_jacobian_pd_test.cpp)
target_link_libraries(softafford_mpc_pd_test PRIVATE softafford_mpc_impl softafford_pd_impl
                      GTest::gtest_main)
gtest_discover_tests(softafford_mpc_pd_test)

# The `mpc` plugin loaded by name on the pd model with the distance feature (SoftAfford::testing).
add_executable(softafford_mpc_plugin_test mpc_controller_test.cpp)
target_link_libraries(softafford_mpc_plugin_test PRIVATE SoftAfford::testing GTest::gtest_main)
add_dependencies(softafford_mpc_plugin_test softafford_plugin_mpc softafford_plugin_pd
                 softafford_plugin_distance)
gtest_discover_tests(softafford_mpc_plugin_test TEST_PREFIX "mpc_plugin.")
