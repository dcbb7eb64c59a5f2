# Tests of the distance feature plugin (helpers: tests/support/feature_test_util.hpp).
add_executable(distance_feature_test distance_test.cpp)
target_link_libraries(distance_feature_test PRIVATE softafford_distance_impl softafford_test_support
                      GTest::gtest_main)
softafford_gtest_discover_tests(distance_feature_test)
