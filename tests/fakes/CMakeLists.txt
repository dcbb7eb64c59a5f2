# The fake bench (issue 12): configs/hardware/ end to end against the fake QTM server and two
# fake UR controllers (plugins/qualisys/tests, plugins/ur/tests), with a simulated phantom
# between them (bench_tissue.*), and the reachability of the bench's target pattern.
if(NOT TARGET softafford_plugin_qualisys OR NOT TARGET softafford_plugin_ur
   OR NOT TARGET softafford_plugin_sim_tissue)
  return()
endif()
# The fakes are the plugins' test libraries; this group is added before the plugins' tests.
if(NOT TARGET softafford_fake_qtm)
  add_library(softafford_fake_qtm STATIC "${PROJECT_SOURCE_DIR}/plugins/qualisys/tests/fake_qtm.cpp")
  target_include_directories(softafford_fake_qtm PUBLIC "${PROJECT_SOURCE_DIR}/plugins/qualisys/tests")
  target_link_libraries(softafford_fake_qtm PUBLIC Threads::Threads)
endif()
if(NOT TARGET softafford_fake_ur)
  add_library(softafford_fake_ur STATIC "${PROJECT_SOURCE_DIR}/plugins/ur/tests/fake_ur_controller.cpp")
  target_include_directories(softafford_fake_ur PUBLIC "${PROJECT_SOURCE_DIR}/plugins/ur/tests")
  target_link_libraries(softafford_fake_ur PUBLIC softafford_ur_impl Threads::Threads)
endif()

add_library(softafford_fake_bench STATIC bench_tissue.cpp bench_rig.cpp)
target_include_directories(softafford_fake_bench PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(softafford_fake_bench PUBLIC softafford_fake_qtm softafford_fake_ur
                      softafford_ur_impl SoftAfford::testing yaml-cpp)
add_dependencies(softafford_fake_bench softafford_plugin_sim_tissue softafford_plugin_pd)

add_executable(bench_pattern_test bench_pattern_test.cpp)
target_link_libraries(bench_pattern_test PRIVATE SoftAfford::testing yaml-cpp GTest::gtest_main)
target_compile_definitions(bench_pattern_test PRIVATE
  CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/hardware" FAKES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(bench_pattern_test softafford_plugin_sim_tissue softafford_plugin_pd)
softafford_gtest_discover_tests(bench_pattern_test TEST_PREFIX "fakes." PROPERTIES TIMEOUT 300)

add_executable(bench_pipeline_test bench_pipeline_test.cpp
               "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
target_include_directories(bench_pipeline_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(bench_pipeline_test PRIVATE softafford_fake_bench GTest::gtest_main)
target_compile_definitions(bench_pipeline_test PRIVATE SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
  CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/hardware" FAKES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(bench_pipeline_test softafford softafford_plugin_qualisys softafford_plugin_ur
                 softafford_plugin_pd softafford_plugin_mpc softafford_plugin_multi_point
                 softafford_plugin_distance softafford_plugin_sim_tissue)
softafford_gtest_discover_tests(bench_pipeline_test TEST_PREFIX "fakes."
                                PROPERTIES TIMEOUT 600)
