# An out-of-tree SoftAfford plugin: the `polygon_area` feature.
#
#   cmake -S examples/custom_feature -B build-example -DCMAKE_PREFIX_PATH=/path/to/prefix
#   cmake --build build-example
#   softafford run examples/custom_feature/polygon_area.yaml --plugin-path build-example
cmake_minimum_required(VERSION 3.22)
project(softafford_polygon_area LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Brings in SoftAfford::sdk (headers + libsoftafford_sdk) and softafford_add_plugin().
find_package(SoftAfford 0.1 REQUIRED)

# The feature itself, as a static library so the unit test can link it too.
add_library(polygon_area_impl STATIC src/polygon_area_feature.cpp)
target_link_libraries(polygon_area_impl PUBLIC SoftAfford::sdk)
target_include_directories(polygon_area_impl PUBLIC src)

# The plugin: softafford_polygon_area.so in this build folder (load with --plugin-path).
softafford_add_plugin(polygon_area SOURCES src/plugin.cpp LIBRARIES polygon_area_impl
                      OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

# Its unit test, when GoogleTest is available.
find_package(GTest QUIET)
if(GTest_FOUND)
  enable_testing()
  add_executable(polygon_area_test test/polygon_area_test.cpp)
  target_link_libraries(polygon_area_test PRIVATE polygon_area_impl GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(polygon_area_test)
endif()
