# The simulated world (sim_tissue). The ctest names keep the prefix "sim." of the former
# tests/sim group.

add_executable(sim_marker_stream_test marker_stream_test.cpp)
target_link_libraries(sim_marker_stream_test PRIVATE softafford_sim_tissue_impl GTest::gtest_main)
softafford_gtest_discover_tests(sim_marker_stream_test TEST_PREFIX "sim.")

add_executable(sim_grasp_test grasp_test.cpp)
target_link_libraries(sim_grasp_test PRIVATE softafford_sim_tissue_impl GTest::gtest_main)
softafford_gtest_discover_tests(sim_grasp_test TEST_PREFIX "sim.")

# These run on the pd model (plugins/pd).
add_executable(sim_tissue_world_test sim_tissue_world_test.cpp)
target_link_libraries(sim_tissue_world_test PRIVATE softafford_sim_tissue_impl softafford_pd_impl
                      softafford_test_support GTest::gtest_main)
softafford_gtest_discover_tests(sim_tissue_world_test TEST_PREFIX "sim.")

# The pre-tension pipeline's full run: tests/configs/pipeline_outcome_test.cpp.

# Interrupts in the world's substeps and the PD solvers; the world's substep bound.
add_executable(sim_interrupt_test interrupt_test.cpp)
target_link_libraries(sim_interrupt_test PRIVATE softafford_sim_tissue_impl softafford_pd_impl
                      GTest::gtest_main)
softafford_gtest_discover_tests(sim_interrupt_test TEST_PREFIX "sim.")
