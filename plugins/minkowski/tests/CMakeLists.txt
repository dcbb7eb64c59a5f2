# Tests of the minkowski affordance metric: support functions and ActionSet::contains, the
# manipulability sets and their Minkowski sums against hand-computed cases, polygon vs
# support-function agreement, and the plugin's keys (loaded by name; the CLI's errors).
add_executable(softafford_minkowski_test
  action_set_support_test.cpp
  minkowski_evaluation_test.cpp
  minkowski_sets_test.cpp)
target_link_libraries(softafford_minkowski_test PRIVATE softafford_minkowski_impl GTest::gtest_main)
softafford_gtest_discover_tests(softafford_minkowski_test)

add_executable(softafford_minkowski_plugin_test minkowski_plugin_test.cpp
               "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
target_include_directories(softafford_minkowski_plugin_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(softafford_minkowski_plugin_test PRIVATE SoftAfford::testing GTest::gtest_main
                      yaml-cpp)
target_compile_definitions(softafford_minkowski_plugin_test PRIVATE
                           SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
                           TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/tests/runtime/configs"
                           TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins")
# The CLI tests run the runtime group's toy pipeline with its test plugins.
add_dependencies(softafford_minkowski_plugin_test softafford softafford_plugin_minkowski
                 softafford_plugin_test_model softafford_plugin_test_world
                 softafford_plugin_test_feature softafford_plugin_test_controller)
softafford_gtest_discover_tests(softafford_minkowski_plugin_test TEST_PREFIX "minkowski_plugin.")
