add_executable(pd_bench pd_bench.cpp)
target_link_libraries(pd_bench PRIVATE softafford_pd_impl benchmark::benchmark)
