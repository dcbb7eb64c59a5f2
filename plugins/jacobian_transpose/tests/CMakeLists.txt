# The jacobian_transpose controller on the pd model (plugins/pd). The ctest names keep the
# prefix "sim." of the former tests/sim group.
add_executable(sim_jacobian_transpose_test jacobian_transpose_test.cpp)
target_link_libraries(sim_jacobian_transpose_test PRIVATE softafford_jacobian_transpose_impl
                      softafford_pd_impl GTest::gtest_main)
softafford_gtest_discover_tests(sim_jacobian_transpose_test TEST_PREFIX "sim.")

# Every key of the plugin's schema reaches the law (the plugin by name against options).
add_executable(jacobian_transpose_keys_test jacobian_transpose_keys_test.cpp)
target_link_libraries(jacobian_transpose_keys_test PRIVATE softafford_jacobian_transpose_impl
                      SoftAfford::testing GTest::gtest_main)
add_dependencies(jacobian_transpose_keys_test softafford_plugin_jacobian_transpose
                 softafford_plugin_pd softafford_plugin_distance)
softafford_gtest_discover_tests(jacobian_transpose_keys_test TEST_PREFIX "sim.")
