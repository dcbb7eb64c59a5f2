# Tests of the fem plugin: constitutive laws, published benchmarks (Cook's membrane, a
# cantilever) and an exact solution (a bar in uniaxial tension), Jacobians against finite
# differences, the PD-vs-FEM comparison core and the generated liver mesh.
add_executable(fem_material_tests material_test.cpp)
target_link_libraries(fem_material_tests PRIVATE softafford_fem_impl GTest::gtest_main)
softafford_gtest_discover_tests(fem_material_tests)

add_executable(fem_cook_membrane_tests cook_membrane_test.cpp)
target_link_libraries(fem_cook_membrane_tests PRIVATE softafford_fem_impl GTest::gtest_main)
softafford_gtest_discover_tests(fem_cook_membrane_tests)

add_executable(fem_jacobian_tests jacobian_test.cpp)
target_link_libraries(fem_jacobian_tests PRIVATE softafford_fem_impl GTest::gtest_main)
softafford_gtest_discover_tests(fem_jacobian_tests)

add_executable(fem_cantilever_tests cantilever_test.cpp)
target_link_libraries(fem_cantilever_tests PRIVATE softafford_fem_impl GTest::gtest_main)
softafford_gtest_discover_tests(fem_cantilever_tests)

# A bar in uniaxial tension (nu > 0) against its exact solution in E and nu.
add_executable(fem_uniaxial_bar_tests uniaxial_bar_test.cpp)
target_link_libraries(fem_uniaxial_bar_tests PRIVATE softafford_fem_impl GTest::gtest_main)
softafford_gtest_discover_tests(fem_uniaxial_bar_tests)

add_executable(fem_model_tests model_test.cpp)
target_link_libraries(fem_model_tests PRIVATE softafford_fem_impl GTest::gtest_main)
softafford_gtest_discover_tests(fem_model_tests)

# core::compareStaticResponse (core/src/model_comparison.cpp), exercised with fem models.
add_executable(fem_model_comparison_tests model_comparison_test.cpp)
target_link_libraries(fem_model_comparison_tests PRIVATE softafford_fem_impl softafford_core
                      softafford_test_support GTest::gtest_main)
softafford_gtest_discover_tests(fem_model_comparison_tests)

# The generated liver meshes: the committed files must be what the script makes, and usable.
add_test(NAME fem_liver_mesh_is_reproducible
         COMMAND sh -c "python3 '${PROJECT_SOURCE_DIR}/scripts/make-liver-mesh' --output '${CMAKE_CURRENT_BINARY_DIR}/liver.msh' && cmp '${CMAKE_CURRENT_BINARY_DIR}/liver.msh' '${PROJECT_SOURCE_DIR}/configs/meshes/liver.msh'")
add_test(NAME fem_liver_fine_mesh_is_reproducible
         COMMAND sh -c "python3 '${PROJECT_SOURCE_DIR}/scripts/make-liver-mesh' --cells 16 10 12 --output '${CMAKE_CURRENT_BINARY_DIR}/liver_fine.msh' && cmp '${CMAKE_CURRENT_BINARY_DIR}/liver_fine.msh' '${PROJECT_SOURCE_DIR}/configs/meshes/liver_fine.msh'")
add_executable(fem_liver_mesh_tests liver_mesh_test.cpp)
target_link_libraries(fem_liver_mesh_tests PRIVATE softafford_fem_impl GTest::gtest_main)
target_compile_definitions(fem_liver_mesh_tests PRIVATE
                           SOFTAFFORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
softafford_gtest_discover_tests(fem_liver_mesh_tests)

# PD vs FEM on the liver (needs the pd plugin's implementation library).
if(TARGET softafford_pd_impl)
  add_executable(fem_pd_comparison_tests pd_comparison_test.cpp)
  target_link_libraries(fem_pd_comparison_tests PRIVATE softafford_fem_impl softafford_pd_impl
                        softafford_core GTest::gtest_main)
  target_compile_definitions(fem_pd_comparison_tests PRIVATE
                             SOFTAFFORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  softafford_gtest_discover_tests(fem_pd_comparison_tests)
endif()

# The plugin through the core's loader and YAML.
add_executable(fem_plugin_tests plugin_test.cpp)
target_link_libraries(fem_plugin_tests PRIVATE softafford_core GTest::gtest_main)
target_compile_definitions(fem_plugin_tests PRIVATE
                           FEM_PLUGIN_DIR="$<TARGET_FILE_DIR:softafford_plugin_fem>")
add_dependencies(fem_plugin_tests softafford_plugin_fem)
softafford_gtest_discover_tests(fem_plugin_tests)
