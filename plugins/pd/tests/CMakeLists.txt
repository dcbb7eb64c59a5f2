foreach(name pd_kernels_test pd_jacobian_test pd_physics_test pd_settle_test pd_simd_test pd_volume_spectrum_test
             pd_triangular_solve_test)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE softafford_pd_impl GTest::gtest_main)
  softafford_gtest_discover_tests(${name})
endforeach()

# core::checkModel (core/src/check_model.cpp) exercised on the PD model.
add_executable(pd_check_model_test pd_check_model_test.cpp)
target_link_libraries(pd_check_model_test PRIVATE softafford_pd_impl softafford_core GTest::gtest_main)
softafford_gtest_discover_tests(pd_check_model_test)
