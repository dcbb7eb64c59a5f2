# One rule for GoogleTest discovery in the whole tree (issue 22): every test executable is
# listed through softafford_gtest_discover_tests, which is gtest_discover_tests with the
# project's discovery timeout. CMake's default (5 s) is too short for an instrumented build on a
# loaded machine: the POST_BUILD `--gtest_list_tests` run of an ASan executable then times out
# and fails the build, so `make test-asan` ran only part of the suite.
include(GoogleTest)

set(SOFTAFFORD_GTEST_DISCOVERY_TIMEOUT 120 CACHE STRING
    "seconds each test executable may take to list its tests (gtest_discover_tests)")

# softafford_gtest_discover_tests(TARGET [gtest_discover_tests options...]): do not pass
# DISCOVERY_TIMEOUT; the project-wide SOFTAFFORD_GTEST_DISCOVERY_TIMEOUT applies.
function(softafford_gtest_discover_tests target)
  if("DISCOVERY_TIMEOUT" IN_LIST ARGN)
    message(FATAL_ERROR "softafford_gtest_discover_tests(${target}): DISCOVERY_TIMEOUT is "
                        "project-wide (SOFTAFFORD_GTEST_DISCOVERY_TIMEOUT), not per test")
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT ${SOFTAFFORD_GTEST_DISCOVERY_TIMEOUT} ${ARGN})
endfunction()
