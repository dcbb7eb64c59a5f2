# `mpc` controller (paper eqs. 6-8): the linearised MPC problem and its NLopt solver, as a
# library independent of the plugin interface. The Controller plugin that wires it to the
# pipeline (feature stack at predicted markers, the model's strain Jacobian) comes next; see
# README.md.
find_package(NLopt REQUIRED)
add_library(softafford_mpc_impl STATIC
  src/horizon_cost.cpp
  src/mpc_problem.cpp
  src/mpc_solver.cpp
  src/scaled_constraints.cpp
  src/strain_rows.cpp)
target_link_libraries(softafford_mpc_impl PUBLIC SoftAfford::sdk NLopt::nlopt)
target_include_directories(softafford_mpc_impl PUBLIC src)
set_target_properties(softafford_mpc_impl PROPERTIES POSITION_INDEPENDENT_CODE ON)
# tests/ (GoogleTest) is added by tests/CMakeLists.txt as the test group of this plugin.
