# The SDK's VTK writer (helpers: tests/support/vtk_test_support.hpp). The ctest names keep the
# prefix "sim." of the former tests/sim group.
add_executable(sim_vtk_writer_test vtk_writer_test.cpp)
target_link_libraries(sim_vtk_writer_test PRIVATE SoftAfford::sdk softafford_test_support
                      GTest::gtest_main)
softafford_gtest_discover_tests(sim_vtk_writer_test TEST_PREFIX "sim.")
