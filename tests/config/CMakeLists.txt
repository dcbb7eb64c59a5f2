# Configuration foundation: Value, parameter schemas, YAML <-> Value.

add_executable(test_value test_value.cpp)
target_link_libraries(test_value PRIVATE SoftAfford::sdk GTest::gtest_main)
softafford_gtest_discover_tests(test_value)

add_executable(test_yaml_value test_yaml_value.cpp test_yaml_override.cpp test_yaml_robustness.cpp
               test_yaml_round_trip.cpp)
target_link_libraries(test_yaml_value PRIVATE softafford_yaml GTest::gtest_main)
target_compile_definitions(test_yaml_value PRIVATE
  SOFTAFFORD_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}" SOFTAFFORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
softafford_gtest_discover_tests(test_yaml_value)

# Schema tests read their input from YAML text, so that every location is a real one.
add_executable(test_schema test_schema.cpp test_schema_node_sets.cpp)
target_link_libraries(test_schema PRIVATE softafford_yaml GTest::gtest_main)
softafford_gtest_discover_tests(test_schema)
