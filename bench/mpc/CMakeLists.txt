add_executable(mpc_bench mpc_bench.cpp)
target_include_directories(mpc_bench PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mpc/tests)
target_link_libraries(mpc_bench PRIVATE softafford_mpc_impl softafford_pd_impl benchmark::benchmark)
