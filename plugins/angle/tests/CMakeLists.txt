# Tests of the angle feature plugin (helpers: tests/support/feature_test_util.hpp).
add_executable(angle_feature_test angle_test.cpp)
target_link_libraries(angle_feature_test PRIVATE softafford_angle_impl softafford_test_support
                      GTest::gtest_main)
softafford_gtest_discover_tests(angle_feature_test)
