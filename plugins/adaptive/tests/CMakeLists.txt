# Tests of the adaptive baseline: Broyden convergence to a known Jacobian, the law's numbers,
# a closed loop on a linear plant, the plugin through the SDK's test helpers, the reachability
# of the multi-point pipelines' targets, and those pipelines end to end (adaptive_runs_test).
include(GoogleTest)
add_executable(softafford_adaptive_test adaptive_baseline_test.cpp broyden_estimator_test.cpp)
target_link_libraries(softafford_adaptive_test PRIVATE softafford_adaptive_impl GTest::gtest_main)
gtest_discover_tests(softafford_adaptive_test)

add_executable(softafford_adaptive_pattern_test plant_pattern_test.cpp)
target_link_libraries(softafford_adaptive_pattern_test PRIVATE SoftAfford::testing yaml-cpp
                      GTest::gtest_main)
target_compile_definitions(softafford_adaptive_pattern_test
                           PRIVATE PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
gtest_discover_tests(softafford_adaptive_pattern_test PROPERTIES TIMEOUT 300)

add_executable(softafford_adaptive_plugin_test adaptive_plugin_test.cpp)
target_link_libraries(softafford_adaptive_plugin_test PRIVATE softafford_adaptive_impl
                      SoftAfford::testing GTest::gtest_main)
target_compile_definitions(softafford_adaptive_plugin_test
                           PRIVATE ADAPTIVE_PLUGIN_DIR="$<TARGET_FILE_DIR:softafford_plugin_adaptive>")
add_dependencies(softafford_adaptive_plugin_test softafford_plugin_adaptive)
gtest_discover_tests(softafford_adaptive_plugin_test)
