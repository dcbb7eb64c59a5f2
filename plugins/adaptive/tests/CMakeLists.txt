# Tests of the adaptive baseline: Broyden convergence to a known Jacobian, the law's numbers,
# a closed loop on a linear plant, the plugin through the SDK's test helpers, the reachability
# of the multi-point pipelines' targets, and those pipelines end to end (adaptive_runs_test).
add_executable(softafford_adaptive_test adaptive_baseline_test.cpp broyden_estimator_test.cpp)
target_link_libraries(softafford_adaptive_test PRIVATE softafford_adaptive_impl GTest::gtest_main)
softafford_gtest_discover_tests(softafford_adaptive_test)

add_executable(softafford_adaptive_pattern_test plant_pattern_test.cpp)
target_link_libraries(softafford_adaptive_pattern_test PRIVATE SoftAfford::testing yaml-cpp
                      GTest::gtest_main)
target_compile_definitions(softafford_adaptive_pattern_test
                           PRIVATE PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
softafford_gtest_discover_tests(softafford_adaptive_pattern_test PROPERTIES TIMEOUT 300)

add_executable(softafford_adaptive_plugin_test adaptive_plugin_test.cpp)
target_link_libraries(softafford_adaptive_plugin_test PRIVATE softafford_adaptive_impl
                      SoftAfford::testing GTest::gtest_main)
target_compile_definitions(softafford_adaptive_plugin_test
                           PRIVATE ADAPTIVE_PLUGIN_DIR="$<TARGET_FILE_DIR:softafford_plugin_adaptive>")
add_dependencies(softafford_adaptive_plugin_test softafford_plugin_adaptive)
softafford_gtest_discover_tests(softafford_adaptive_plugin_test)

# The adaptive pipelines end to end through the CLI (configs/paper/strain_limit_adaptive.yaml and
# the negative control on multi_point_2d.yaml; the multi-point five-seed runs are in
# plugins/mpc/tests/multi_point_comparison_test.cpp).
add_executable(softafford_adaptive_runs_test adaptive_runs_test.cpp
                                             "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
target_include_directories(softafford_adaptive_runs_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(softafford_adaptive_runs_test PRIVATE GTest::gtest_main yaml-cpp)
target_compile_definitions(softafford_adaptive_runs_test PRIVATE
                           SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
                           PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(softafford_adaptive_runs_test softafford softafford_plugin_adaptive softafford_plugin_mpc)
softafford_gtest_discover_tests(softafford_adaptive_runs_test PROPERTIES TIMEOUT 600)

# Every key of the `adaptive` schema reaches the law (the plugin against AdaptiveController
# built from the key's settings, and against the default), and the Broyden update converges on
# a plant that changes after the probes where the frozen estimate does not (AdaptiveKeys.*).
add_executable(softafford_adaptive_keys_test adaptive_keys_test.cpp)
target_link_libraries(softafford_adaptive_keys_test PRIVATE softafford_adaptive_impl
                      SoftAfford::testing GTest::gtest_main)
target_compile_definitions(softafford_adaptive_keys_test
                           PRIVATE ADAPTIVE_PLUGIN_DIR="$<TARGET_FILE_DIR:softafford_plugin_adaptive>")
add_dependencies(softafford_adaptive_keys_test softafford_plugin_adaptive)
softafford_gtest_discover_tests(softafford_adaptive_keys_test)
