# The out-of-tree example controller (examples/custom_controller), built in the tree as well
# so that every build (sanitizers included) runs its unit test and its pipeline; the install
# test (tests/install) builds it against an installed prefix only.
set(example "${PROJECT_SOURCE_DIR}/examples/custom_controller")
set(example_plugins "${CMAKE_CURRENT_BINARY_DIR}/plugins")
add_library(example_damped_least_squares_impl STATIC "${example}/src/damped_least_squares.cpp")
target_link_libraries(example_damped_least_squares_impl PUBLIC SoftAfford::sdk)
target_include_directories(example_damped_least_squares_impl PUBLIC "${example}/src")
softafford_add_plugin(damped_least_squares SOURCES "${example}/src/plugin.cpp"
                      LIBRARIES example_damped_least_squares_impl
                      OUTPUT_DIRECTORY "${example_plugins}" NO_INSTALL)

add_executable(example_damped_least_squares_test "${example}/test/damped_least_squares_test.cpp")
target_link_libraries(example_damped_least_squares_test PRIVATE example_damped_least_squares_impl
                      SoftAfford::testing GTest::gtest_main)
target_compile_definitions(example_damped_least_squares_test PRIVATE
                           EXAMPLE_PLUGIN_DIR="${example_plugins}")
add_dependencies(example_damped_least_squares_test softafford_plugin_damped_least_squares
                 softafford_plugin_pd softafford_plugin_distance)
softafford_gtest_discover_tests(example_damped_least_squares_test TEST_PREFIX "examples.")

# Its pipeline end to end through the CLI, the outcome figures asserted.
add_executable(example_outcome_test example_outcome_test.cpp
               "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
target_include_directories(example_outcome_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(example_outcome_test PRIVATE GTest::gtest_main yaml-cpp)
target_compile_definitions(example_outcome_test PRIVATE
                           SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
                           EXAMPLE_DIR="${example}" EXAMPLE_PLUGIN_DIR="${example_plugins}")
add_dependencies(example_outcome_test softafford softafford_plugin_damped_least_squares)
softafford_gtest_discover_tests(example_outcome_test TEST_PREFIX "examples.run."
                                PROPERTIES TIMEOUT 600)
