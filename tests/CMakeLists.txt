# Every folder here with a CMakeLists.txt is one group of tests. SOFTAFFORD_TEST_GROUPS
# (a ;-list of folder names) restricts the build to some groups; empty means all.
set(SOFTAFFORD_TEST_GROUPS "" CACHE STRING "test folders to build (empty: all)")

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
