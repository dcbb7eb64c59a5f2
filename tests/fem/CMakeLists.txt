# Tests of the fem plugin: constitutive laws, published benchmarks (Cook's membrane, a
# cantilever), Jacobians against finite differences, the PD-vs-FEM comparison core and the
# generated liver mesh.
include(GoogleTest)
add_executable(fem_material_tests material_test.cpp)
target_link_libraries(fem_material_tests PRIVATE softafford_fem_impl GTest::gtest_main)
gtest_discover_tests(fem_material_tests)

add_executable(fem_cook_membrane_tests cook_membrane_test.cpp)
target_link_libraries(fem_cook_membrane_tests PRIVATE softafford_fem_impl GTest::gtest_main)
gtest_discover_tests(fem_cook_membrane_tests)

add_executable(fem_jacobian_tests jacobian_test.cpp)
target_link_libraries(fem_jacobian_tests PRIVATE softafford_fem_impl GTest::gtest_main)
gtest_discover_tests(fem_jacobian_tests)

add_executable(fem_cantilever_tests cantilever_test.cpp)
target_link_libraries(fem_cantilever_tests PRIVATE softafford_fem_impl GTest::gtest_main)
gtest_discover_tests(fem_cantilever_tests)

add_executable(fem_model_tests model_test.cpp)
target_link_libraries(fem_model_tests PRIVATE softafford_fem_impl GTest::gtest_main)
gtest_discover_tests(fem_model_tests)

# core::compareStaticResponse (core/src/model_comparison.cpp), exercised with fem models.
add_executable(fem_model_comparison_tests model_comparison_test.cpp)
target_link_libraries(fem_model_comparison_tests PRIVATE softafford_fem_impl softafford_core
                      GTest::gtest_main)
gtest_discover_tests(fem_model_comparison_tests)
