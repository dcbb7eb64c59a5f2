# `fem` deformation model: nonlinear FEM (linear triangles / tetrahedra), Newton + CHOLMOD,
# exact Jacobians. An independent reference for the PD model.
add_library(softafford_fem_impl STATIC
  src/fem_material.cpp
  src/fem_planar.cpp
  src/fem_elastic_system.cpp
  src/fem_strain.cpp
  src/fem_loads.cpp
  src/fem_model.cpp
  src/fem_newton.cpp
  src/fem_parameters.cpp)
target_link_libraries(softafford_fem_impl PUBLIC SoftAfford::sdk SuiteSparse::CHOLMOD)
target_include_directories(softafford_fem_impl PUBLIC src)
softafford_add_plugin(fem SOURCES src/plugin.cpp LIBRARIES softafford_fem_impl)
