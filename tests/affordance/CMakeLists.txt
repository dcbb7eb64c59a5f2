# The affordance ranking (core/src/affordance_ranking.hpp, candidate_jacobians.hpp): the
# distance filter, exact Jacobians against direct solves, a ranking known by symmetry, the
# `affordance` CLI and its errors, `contacts: auto` (and its run's score), the manipulability
# sets file and figure (Fig. 7), and the validation sweep's subset.
set(affordance_test_defs
  SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
  TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins"
  PLUGIN_DIR="${CMAKE_BINARY_DIR}/${SOFTAFFORD_PLUGIN_SUBDIR}"
  AFFORDANCE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

file(GLOB affordance_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(src ${affordance_tests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
  target_link_libraries(${name} PRIVATE softafford_core softafford_test_support GTest::gtest_main yaml-cpp)
  target_compile_definitions(${name} PRIVATE ${affordance_test_defs})
  add_dependencies(${name} softafford softafford_plugin_test_affordance softafford_plugin_pd
                   softafford_plugin_minkowski
                   softafford_plugin_sim_tissue softafford_plugin_distance
                   softafford_plugin_jacobian_transpose softafford_plugin_mpc)
  softafford_gtest_discover_tests(${name})
endforeach()
