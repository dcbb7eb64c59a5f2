# The affordance ranking: all pairs of setup.md's 27 candidates, all triples of the 60 free
# boundary nodes of a finer mesh, superposition and exact Jacobians (issue 11's targets).
add_executable(affordance_bench affordance_bench.cpp)
target_link_libraries(affordance_bench PRIVATE softafford_core benchmark::benchmark_main)
target_compile_definitions(affordance_bench PRIVATE
  PLUGIN_DIR="${CMAKE_BINARY_DIR}/${SOFTAFFORD_PLUGIN_SUBDIR}"
  BENCH_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PROJECT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(affordance_bench softafford_plugin_pd softafford_plugin_minkowski
                 softafford_plugin_distance softafford_plugin_sim_tissue softafford_plugin_mpc)
