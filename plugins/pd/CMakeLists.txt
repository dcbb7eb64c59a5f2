# Differentiable Projective Dynamics model (issue 3).
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_library(softafford_pd_impl STATIC
  src/batched_eigen3.cpp
  src/batched_polar3.cpp
  src/batched_volume_spectrum3.cpp
  src/simd_path.cpp
  src/tet_hessian_batch.cpp
  src/tet_hessian_blocks.cpp
  src/tet_stretch_batch.cpp
  src/triangular_solve.cpp
  src/volume_spectrum.cpp
  src/cholmod_factor.cpp
  src/hessian_preconditioner.cpp
  src/constraint_group.cpp
  src/krylov.cpp
  src/mesh_constraints.cpp
  src/pd_model.cpp
  src/pd_sensitivity.cpp
  src/pd_settings.cpp
  src/pd_settle.cpp
  src/pd_strain.cpp
  src/pd_system.cpp
  src/rotation_kernels.cpp
  src/step_matrix_diagnosis.cpp)
# The batched element kernels: vectorised lane loops (square roots included), compiled for
# several instruction sets inside the file and chosen at run time (batched_eigen3.hpp). Plain
# arrays only cross its interface, so no Eigen type meets code built with other flags.
set_source_files_properties(src/batched_eigen3.cpp src/batched_polar3.cpp src/batched_volume_spectrum3.cpp src/tet_hessian_batch.cpp src/triangular_solve.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
target_link_libraries(softafford_pd_impl PUBLIC SoftAfford::sdk SuiteSparse::CHOLMOD
                      OpenMP::OpenMP_CXX)
target_include_directories(softafford_pd_impl PUBLIC src)
set_target_properties(softafford_pd_impl PROPERTIES POSITION_INDEPENDENT_CODE ON)
softafford_add_plugin(pd SOURCES src/plugin.cpp LIBRARIES softafford_pd_impl)
