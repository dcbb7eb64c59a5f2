# Every folder here with a CMakeLists.txt is one group of tests, and so is every plugin's
# tests folder (plugins/NAME/tests, the group named NAME). SOFTAFFORD_TEST_GROUPS (a ;-list of
# group names) restricts the build to some groups; empty means all.
set(SOFTAFFORD_TEST_GROUPS "" CACHE STRING "test groups to build: tests/ folder or plugin names (empty: all)")

# Header-only helpers that several groups share (tests/support, not a group itself).
add_library(softafford_test_support INTERFACE)
target_include_directories(softafford_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(softafford_test_support INTERFACE SoftAfford::sdk)
file(GLOB test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT test_dirs)
foreach(dir ${test_dirs})
  get_filename_component(group "${dir}" NAME)
  if(SOFTAFFORD_TEST_GROUPS AND NOT group IN_LIST SOFTAFFORD_TEST_GROUPS)
    continue()
  endif()
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()

# The plugins' own tests, after the groups above: they may use tests/support and the runtime
# group's test plugins (TEST_PLUGIN_DIR).
file(GLOB plugin_dirs LIST_DIRECTORIES true "${PROJECT_SOURCE_DIR}/plugins/*")
list(SORT plugin_dirs)
foreach(dir ${plugin_dirs})
  get_filename_component(group "${dir}" NAME)
  if(SOFTAFFORD_TEST_GROUPS AND NOT group IN_LIST SOFTAFFORD_TEST_GROUPS)
    continue()
  endif()
  if(EXISTS "${dir}/tests/CMakeLists.txt")
    add_subdirectory("${dir}/tests" "${PROJECT_BINARY_DIR}/plugins/${group}/tests")
  endif()
endforeach()
