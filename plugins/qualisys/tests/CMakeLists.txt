# The qualisys sensor plugin: its packet and label parsers (a malformed-packet corpus), and
# the source against the fake QTM server (fake_qtm.*, here) on 127.0.0.1.
find_package(Threads REQUIRED)

if(NOT TARGET softafford_fake_qtm)  # tests/fakes may have added it (it is added first)
  add_library(softafford_fake_qtm STATIC fake_qtm.cpp)
  target_include_directories(softafford_fake_qtm PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(softafford_fake_qtm PUBLIC Threads::Threads)
endif()

add_executable(qualisys_parser_test qtm_packet_test.cpp qtm_labels_test.cpp)
target_link_libraries(qualisys_parser_test PRIVATE softafford_qualisys_parser softafford_fake_qtm
                      GTest::gtest_main)
softafford_gtest_discover_tests(qualisys_parser_test TEST_PREFIX "qualisys.")

add_executable(qualisys_source_test qualisys_source_test.cpp qualisys_unlabelled_test.cpp)
target_link_libraries(qualisys_source_test PRIVATE softafford_qualisys_impl softafford_fake_qtm
                      softafford_core GTest::gtest_main)
softafford_gtest_discover_tests(qualisys_source_test TEST_PREFIX "qualisys."
                                PROPERTIES TIMEOUT 120)

# The fuzz target over its seed corpus with the normal compiler (scripts/fuzz fuzzes it).
if(NOT SOFTAFFORD_FUZZ)
  add_executable(fuzz_qtm_packet_replay "${PROJECT_SOURCE_DIR}/plugins/qualisys/fuzz/fuzz_qtm_packet.cpp"
                 "${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp")
  target_link_libraries(fuzz_qtm_packet_replay PRIVATE softafford_qualisys_parser)
  add_test(NAME fuzz.replay.qtm_packet
           COMMAND fuzz_qtm_packet_replay "${PROJECT_SOURCE_DIR}/plugins/qualisys/fuzz/corpus")
  set_tests_properties(fuzz.replay.qtm_packet PROPERTIES TIMEOUT 120)
endif()

# End to end: the CLI with the qualisys plugin and the runtime tests' actuator/feature/
# controller plugins, against the fake.
# (tests/runtime builds those plugins; tests/CMakeLists.txt adds it before the plugins' tests.)
if(TARGET softafford AND TARGET softafford_plugin_test_actuator)
  add_executable(qualisys_run_test qualisys_run_test.cpp
                 "${PROJECT_SOURCE_DIR}/tests/runtime/cli_runner.cpp")
  target_include_directories(qualisys_run_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/runtime")
  target_link_libraries(qualisys_run_test PRIVATE softafford_fake_qtm GTest::gtest_main yaml-cpp)
  target_compile_definitions(qualisys_run_test PRIVATE
    SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
    TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins"
    QUALISYS_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
  add_dependencies(qualisys_run_test softafford softafford_plugin_qualisys
                   softafford_plugin_test_actuator softafford_plugin_test_feature
                   softafford_plugin_test_controller)
  softafford_gtest_discover_tests(qualisys_run_test TEST_PREFIX "qualisys."
                                  PROPERTIES TIMEOUT 180)
endif()
