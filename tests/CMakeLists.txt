# Every folder here with a CMakeLists.txt is one group of tests, and so is every plugin's
# tests folder (plugins/NAME/tests, the group named NAME). SOFTAFFORD_TEST_GROUPS (a ;-list of
# group names) restricts the build to some groups; empty means all.
set(SOFTAFFORD_TEST_GROUPS "" CACHE STRING "test groups to build: tests/ folder or plugin names (empty: all)")

# Header-only helpers that several groups share (tests/support, not a group itself).
add_library(softafford_test_support INTERFACE)
target_include_directories(softafford_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(softafford_test_support INTERFACE SoftAfford::sdk)
# The tests/ groups first, then the plugins' tests: those may use the runtime group's test
# plugins (TEST_PLUGIN_DIR).
file(GLOB test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
file(GLOB plugin_test_dirs LIST_DIRECTORIES true "${PROJECT_SOURCE_DIR}/plugins/*/tests")
list(SORT test_dirs)
list(SORT plugin_test_dirs)
foreach(dir IN LISTS test_dirs plugin_test_dirs)
  file(RELATIVE_PATH path "${PROJECT_SOURCE_DIR}" "${dir}")
  get_filename_component(group "${dir}" NAME)
  if(path MATCHES "^plugins/([^/]+)/tests$")
    set(group "${CMAKE_MATCH_1}")
  endif()
  if(SOFTAFFORD_TEST_GROUPS AND NOT group IN_LIST SOFTAFFORD_TEST_GROUPS)
    continue()
  endif()
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}" "${PROJECT_BINARY_DIR}/${path}")
  endif()
endforeach()
