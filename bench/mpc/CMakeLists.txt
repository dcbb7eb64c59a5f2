add_executable(mpc_bench mpc_bench.cpp)
target_include_directories(mpc_bench PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mpc/tests)
target_link_libraries(mpc_bench PRIVATE softafford_mpc_impl softafford_pd_impl benchmark::benchmark)

# The MPC solve with every strain bound and the whole control tick, on the pre-tension sheet
# and on the liver (mpc_tick_bench.cpp).
add_executable(mpc_tick_bench mpc_tick_bench.cpp)
target_include_directories(mpc_tick_bench PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mpc/tests)
target_link_libraries(mpc_tick_bench PRIVATE softafford_mpc_impl softafford_pd_impl
                      benchmark::benchmark)
target_compile_definitions(mpc_tick_bench PRIVATE
                           SOFTAFFORD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
