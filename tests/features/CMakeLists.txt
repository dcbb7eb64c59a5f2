# The core's FeatureStack (on the three feature plugins) and the SDK's Jacobian checker; each
# feature plugin's own tests are in plugins/NAME/tests. The FeatureStack source is compiled in
# directly so that these tests do not depend on the rest of the core.
add_executable(softafford_features_test
  feature_stack_test.cpp
  jacobian_check_test.cpp
  ${PROJECT_SOURCE_DIR}/core/src/feature_stack.cpp)
target_include_directories(softafford_features_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(softafford_features_test PRIVATE
  softafford_distance_impl softafford_angle_impl softafford_multi_point_impl
  SoftAfford::sdk softafford_test_support GTest::gtest_main)
softafford_gtest_discover_tests(softafford_features_test)
