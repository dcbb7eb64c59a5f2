# `mpc` controller (paper eqs. 6-8): the linearised MPC problem and its NLopt solver
# (softafford_mpc_impl, independent of the plugin interface) and the Controller plugin that
# wires it to the pipeline (model Jacobian and strain gradient, the feature stack at
# predicted markers, the pipeline's limits). See README.md.
find_package(NLopt REQUIRED)
add_library(softafford_mpc_impl STATIC
  src/horizon_cost.cpp
  src/mpc_controller.cpp
  src/mpc_parameters.cpp
  src/mpc_problem.cpp
  src/mpc_solver.cpp
  src/scaled_constraints.cpp
  src/strain_rows.cpp)
target_link_libraries(softafford_mpc_impl PUBLIC SoftAfford::sdk NLopt::nlopt)
target_include_directories(softafford_mpc_impl PUBLIC src)
set_target_properties(softafford_mpc_impl PROPERTIES POSITION_INDEPENDENT_CODE ON)
softafford_add_plugin(mpc SOURCES src/plugin.cpp LIBRARIES softafford_mpc_impl)
# tests/ (GoogleTest) is added by tests/CMakeLists.txt as the test group of this plugin.
