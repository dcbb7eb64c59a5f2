# The jacobian_transpose controller on the pd model (plugins/pd). The ctest names keep the
# prefix "sim." of the former tests/sim group.
add_executable(sim_jacobian_transpose_test jacobian_transpose_test.cpp)
target_link_libraries(sim_jacobian_transpose_test PRIVATE softafford_jacobian_transpose_impl
                      softafford_pd_impl GTest::gtest_main)
softafford_gtest_discover_tests(sim_jacobian_transpose_test TEST_PREFIX "sim.")
