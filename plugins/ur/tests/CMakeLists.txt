# The ur driver (issue 12): packet codec, frames and limits, the driver against the fake UR
# controller (fake_ur_controller.*, here), and CLI runs against the fake.
if(NOT TARGET softafford_fake_ur)
  add_library(softafford_fake_ur STATIC fake_ur_controller.cpp)
  target_include_directories(softafford_fake_ur PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(softafford_fake_ur PUBLIC softafford_ur_impl Threads::Threads)
endif()

foreach(name ur_protocol_test ur_frames_test ur_actuator_test)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE softafford_ur_impl softafford_fake_ur softafford_core
                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    UR_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus/rtde")
  softafford_gtest_discover_tests(${name} PROPERTIES TIMEOUT 120)
endforeach()

# The fuzz target over its seed corpus with the normal compiler (scripts/fuzz fuzzes it).
if(NOT SOFTAFFORD_FUZZ)
  add_executable(fuzz_rtde_stream_replay "${PROJECT_SOURCE_DIR}/plugins/ur/fuzz/fuzz_rtde_stream.cpp"
                 "${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp")
  target_link_libraries(fuzz_rtde_stream_replay PRIVATE softafford_ur_protocol)
  add_test(NAME fuzz.replay.rtde_stream
           COMMAND fuzz_rtde_stream_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus/rtde")
  set_tests_properties(fuzz.replay.rtde_stream PROPERTIES TIMEOUT 120)
endif()

# CLI runs need the runtime group's test plugins (tests/CMakeLists.txt adds tests/runtime
# before the plugins' tests).
if(NOT TARGET softafford_plugin_test_sensor)
  return()
endif()
add_executable(ur_run_test ur_run_test.cpp "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
target_include_directories(ur_run_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
target_link_libraries(ur_run_test PRIVATE softafford_fake_ur GTest::gtest_main yaml-cpp)
target_compile_definitions(ur_run_test PRIVATE
  SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
  TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins"
  UR_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
add_dependencies(ur_run_test softafford softafford_plugin_ur softafford_plugin_test_sensor
                 softafford_plugin_test_feature softafford_plugin_test_controller)
softafford_gtest_discover_tests(ur_run_test PROPERTIES TIMEOUT 180)
