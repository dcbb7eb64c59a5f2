cmake_minimum_required(VERSION 3.22)
project(SoftAfford VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Model-based manipulation of soft tissue: PD models, features, MPC, affordance")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# ccache, where installed, makes rebuilds cheap; nothing depends on it.
find_program(SOFTAFFORD_CCACHE ccache)
if(SOFTAFFORD_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SOFTAFFORD_CCACHE}")
endif()

option(SOFTAFFORD_WERROR "Treat warnings as errors" ON)
option(SOFTAFFORD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SOFTAFFORD_BUILD_TESTS "Build tests" ON)
option(SOFTAFFORD_BUILD_BENCH "Build benchmarks" ON)

include(GNUInstallDirs)
# Layout shared by the build tree and the install prefix: bin/softafford finds its plugins in
# ../lib/softafford/plugins relative to itself.
set(SOFTAFFORD_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/softafford/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(SOFTAFFORD_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${SOFTAFFORD_PLUGIN_SUBDIR}")

add_compile_options(-Wall -Wextra)
if(SOFTAFFORD_WERROR)
  add_compile_options(-Werror)
endif()
if(SOFTAFFORD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 reports false -Wmaybe-uninitialized warnings inside libstdc++'s <regex> (std::function
  # copies in _NFA::_M_insert_repeat) in this instrumented -O1 build.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer builds of tests/fuzz (clang only; scripts/fuzz configures them): every library is
# instrumented for coverage, the fuzz targets link libFuzzer's main.
option(SOFTAFFORD_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
if(SOFTAFFORD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOFTAFFORD_FUZZ needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
find_package(Cholmod REQUIRED)

# Git commit for `softafford --version` and summary.json.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE SOFTAFFORD_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SOFTAFFORD_GIT_COMMIT)
  set(SOFTAFFORD_GIT_COMMIT "unknown")
endif()

include(cmake/SoftAffordPlugin.cmake)

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(plugins)

if(SOFTAFFORD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(cmake/SoftAffordTesting.cmake)
  add_subdirectory(tests)
endif()
if(SOFTAFFORD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
