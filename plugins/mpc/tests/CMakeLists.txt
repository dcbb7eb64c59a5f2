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
