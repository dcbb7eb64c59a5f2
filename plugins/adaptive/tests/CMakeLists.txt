# Tests of the adaptive baseline: Broyden convergence to a known Jacobian, the law's numbers,
# a closed loop on a linear plant.
include(GoogleTest)
add_executable(softafford_adaptive_test adaptive_baseline_test.cpp broyden_estimator_test.cpp)
target_link_libraries(softafford_adaptive_test PRIVATE softafford_adaptive_impl GTest::gtest_main)
gtest_discover_tests(softafford_adaptive_test)
