# `softafford compare` and `softafford plot`: the t distribution and Welch's test against
# published and analytic values, the CLI on real short runs and on hand-written run
# directories, its errors, and the PNG figures.
foreach(name student_t_test welch_test_test)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE softafford_core GTest::gtest_main)
  softafford_gtest_discover_tests(${name})
endforeach()
foreach(name compare_cli_test plot_cli_test)
  add_executable(${name} ${name}.cpp run_directories.cpp
                 "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
  target_link_libraries(${name} PRIVATE softafford_test_support GTest::gtest_main yaml-cpp)
  target_compile_definitions(${name} PRIVATE SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
                             PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(${name} softafford)
  softafford_gtest_discover_tests(${name} PROPERTIES TIMEOUT 300)
endforeach()
