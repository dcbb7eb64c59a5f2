# Feature plugins (distance, angle, multi_point), the core's FeatureStack and the SDK's
# Jacobian checker. The FeatureStack source is compiled in directly so that these tests do
# not depend on the rest of the core.
add_executable(softafford_features_test
  distance_test.cpp
  angle_test.cpp
  multi_point_test.cpp
  feature_stack_test.cpp
  jacobian_check_test.cpp
  ${PROJECT_SOURCE_DIR}/core/src/feature_stack.cpp)
target_include_directories(softafford_features_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(softafford_features_test PRIVATE
  softafford_distance_impl softafford_angle_impl softafford_multi_point_impl
  SoftAfford::sdk softafford_test_support GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(softafford_features_test)
