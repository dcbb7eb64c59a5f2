# An out-of-tree SoftAfford plugin: the `damped_least_squares` controller.
#
#   cmake -S examples/custom_controller -B build-controller -DCMAKE_PREFIX_PATH=/path/to/prefix
#   cmake --build build-controller && ctest --test-dir build-controller
#   softafford run examples/custom_controller/pretension_dls.yaml --plugin-path build-controller
cmake_minimum_required(VERSION 3.22)
project(softafford_damped_least_squares LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# SoftAfford::sdk, SoftAfford::testing (plugins by name in unit tests), softafford_add_plugin().
find_package(SoftAfford 0.1 REQUIRED)

# The controller itself, as a static library so the unit test can link it too.
add_library(damped_least_squares_impl STATIC src/damped_least_squares.cpp)
target_link_libraries(damped_least_squares_impl PUBLIC SoftAfford::sdk)
target_include_directories(damped_least_squares_impl PUBLIC src)

# The plugin: softafford_damped_least_squares.so in this build folder (--plugin-path).
softafford_add_plugin(damped_least_squares SOURCES src/plugin.cpp
                      LIBRARIES damped_least_squares_impl OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

# Its unit test, when GoogleTest is available: the installed `pd` and `distance` plugins and
# this folder's own plugin, created by name through SoftAfford::testing.
find_package(GTest QUIET)
if(GTest_FOUND)
  enable_testing()
  add_executable(damped_least_squares_test test/damped_least_squares_test.cpp)
  target_link_libraries(damped_least_squares_test PRIVATE damped_least_squares_impl
                        SoftAfford::testing GTest::gtest_main)
  target_compile_definitions(damped_least_squares_test PRIVATE
                             EXAMPLE_PLUGIN_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(damped_least_squares_test softafford_plugin_damped_least_squares)
  include(GoogleTest)
  gtest_discover_tests(damped_least_squares_test)
endif()
