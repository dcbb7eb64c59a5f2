# Tests of the multi_point feature plugin (helpers: tests/support/feature_test_util.hpp).
add_executable(multi_point_feature_test multi_point_test.cpp)
target_link_libraries(multi_point_feature_test PRIVATE softafford_multi_point_impl softafford_test_support
                      GTest::gtest_main)
softafford_gtest_discover_tests(multi_point_feature_test)
