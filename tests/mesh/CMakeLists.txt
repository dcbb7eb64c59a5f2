# SDK mesh library: generators, Gmsh import, validation, node sets, markers, mesh: section.
add_executable(mesh_tests
  test_generators.cpp
  test_gmsh_reader.cpp
  test_gmsh_malformed.cpp
  test_node_selection.cpp
  test_point_embedding.cpp
  test_mesh_section.cpp
  test_shared_meshes.cpp)
target_link_libraries(mesh_tests PRIVATE SoftAfford::sdk GTest::gtest_main)
target_compile_definitions(mesh_tests PRIVATE
  SOFTAFFORD_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")
softafford_gtest_discover_tests(mesh_tests)
