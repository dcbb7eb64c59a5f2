find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)  # Debian libasio-dev (standalone, header-only)
# The RTDE codec alone: pure functions over byte spans, no sockets (the fuzz target links it).
add_library(softafford_ur_protocol STATIC src/rtde_protocol.cpp)
target_include_directories(softafford_ur_protocol PUBLIC src)
set_target_properties(softafford_ur_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(softafford_ur_impl STATIC src/rtde_client.cpp
            src/arm_frame.cpp src/motion_limits.cpp src/arm_safety.cpp
            src/follower_program.cpp src/ur_schema.cpp src/ur_actuator.cpp)
set_target_properties(softafford_ur_impl PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(softafford_ur_impl PUBLIC softafford_ur_protocol SoftAfford::sdk
                      Eigen3::Eigen Threads::Threads)
target_include_directories(softafford_ur_impl PUBLIC src SYSTEM PRIVATE "${ASIO_INCLUDE_DIR}")
target_compile_definitions(softafford_ur_impl PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
softafford_add_plugin(ur SOURCES src/plugin.cpp LIBRARIES softafford_ur_impl)

# libFuzzer target for the RTDE decoders (fuzz/fuzz_rtde_stream.cpp): built in the project's
# fuzz configuration (-DSOFTAFFORD_FUZZ=ON with clang; scripts/fuzz runs it from the seed
# corpus tests/corpus/rtde). The normal build replays that corpus through it
# (ctest fuzz.replay.rtde_stream, tests/CMakeLists.txt).
if(SOFTAFFORD_FUZZ)
  add_executable(fuzz_rtde_stream fuzz/fuzz_rtde_stream.cpp)
  target_link_options(fuzz_rtde_stream PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_rtde_stream PRIVATE softafford_ur_protocol)
endif()
