# Runtime tests: test-only plugins for every interface, broken plugins for the loader, and
# end-to-end runs of the CLI.
set(TEST_PLUGIN_DIR "${CMAKE_BINARY_DIR}/test-plugins")
set(BAD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/bad-plugins")
set(test_plugins test_model test_world test_feature test_controller test_sensor test_actuator
                 test_affordance)
set(test_plugin_targets "")
foreach(p ${test_plugins})
  list(APPEND test_plugin_targets softafford_plugin_${p})
  softafford_add_plugin(${p} SOURCES plugins/${p}.cpp OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
endforeach()
target_link_libraries(softafford_plugin_test_model PRIVATE softafford_test_support)

# Broken plugins, each alone in its own folder.
softafford_add_plugin(badabi SOURCES bad_plugins/badabi.cpp OUTPUT_DIRECTORY "${BAD_PLUGIN_DIR}/abi" NO_INSTALL)
target_compile_definitions(softafford_plugin_badabi PRIVATE SOFTAFFORD_ABI_VERSION_OVERRIDE=999)
softafford_add_plugin(oldabi SOURCES bad_plugins/oldabi.cpp OUTPUT_DIRECTORY "${BAD_PLUGIN_DIR}/oldabi" NO_INSTALL)
target_compile_definitions(softafford_plugin_oldabi PRIVATE SOFTAFFORD_ABI_VERSION_OVERRIDE=2)
softafford_add_plugin(noentry SOURCES bad_plugins/noentry.cpp OUTPUT_DIRECTORY "${BAD_PLUGIN_DIR}/noentry" NO_INSTALL)
softafford_add_plugin(wrongname SOURCES bad_plugins/wrongname.cpp OUTPUT_DIRECTORY "${BAD_PLUGIN_DIR}/wrongname" NO_INSTALL)
softafford_add_plugin(shadowing SOURCES bad_plugins/shadowing.cpp OUTPUT_DIRECTORY "${BAD_PLUGIN_DIR}/shadowing" NO_INSTALL)
add_library(softafford_test_entry_provider SHARED bad_plugins/provider.cpp)
target_link_libraries(softafford_test_entry_provider PRIVATE SoftAfford::sdk)
set_target_properties(softafford_test_entry_provider PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${BAD_PLUGIN_DIR}/provider")
softafford_add_plugin(borrowed SOURCES bad_plugins/borrowed.cpp
  LIBRARIES softafford_test_entry_provider OUTPUT_DIRECTORY "${BAD_PLUGIN_DIR}/borrowed" NO_INSTALL)
target_link_options(softafford_plugin_borrowed PRIVATE -Wl,--no-as-needed)
file(MAKE_DIRECTORY "${BAD_PLUGIN_DIR}/notalib")
file(WRITE "${BAD_PLUGIN_DIR}/notalib/softafford_notalib.so" "this is a text file, not ELF\n")

set(runtime_test_defs
  SOFTAFFORD_CLI="$<TARGET_FILE:softafford>"
  TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}"
  BAD_PLUGIN_DIR="${BAD_PLUGIN_DIR}"
  TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

file(GLOB runtime_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(src ${runtime_tests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} cli_runner.cpp)
  target_link_libraries(${name} PRIVATE softafford_core GTest::gtest_main yaml-cpp)
  target_compile_definitions(${name} PRIVATE ${runtime_test_defs})
  add_dependencies(${name} softafford ${test_plugin_targets} softafford_plugin_badabi softafford_plugin_oldabi
                   softafford_plugin_noentry softafford_plugin_wrongname softafford_plugin_borrowed
                   softafford_plugin_shadowing)
  softafford_gtest_discover_tests(${name})
endforeach()
target_link_libraries(model_stage_test PRIVATE softafford_test_support)  # StateHoldingModel
