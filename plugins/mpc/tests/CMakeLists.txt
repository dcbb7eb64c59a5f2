# Tests of the MPC library: closed-form references, binding bounds, gradients by finite
# differences, and the strain Jacobian composition on the PD model.
find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()
add_executable(softafford_mpc_test
  horizon_cost_test.cpp
  mpc_solver_test.cpp
  strain_rows_test.cpp)
target_link_libraries(softafford_mpc_test PRIVATE softafford_mpc_impl GTest::gtest_main)
gtest_discover_tests(softafford_mpc_test)
