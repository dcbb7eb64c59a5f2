# The SDK's test helpers for plugin authors: PluginLoader (SoftAfford::testing, plugins by
# name from YAML snippets) and ControlInputBuilder (libsoftafford_sdk).
add_executable(sdk_testing_test plugin_loader_test.cpp control_input_builder_test.cpp)
target_link_libraries(sdk_testing_test PRIVATE SoftAfford::testing GTest::gtest_main)
target_compile_definitions(sdk_testing_test PRIVATE
                           BUILD_PLUGIN_DIR="${SOFTAFFORD_PLUGIN_OUTPUT_DIR}")
add_dependencies(sdk_testing_test softafford_plugin_pd softafford_plugin_distance
                 softafford_plugin_jacobian_transpose softafford_plugin_sim_tissue)
softafford_gtest_discover_tests(sdk_testing_test TEST_PREFIX "sdk_testing.")
