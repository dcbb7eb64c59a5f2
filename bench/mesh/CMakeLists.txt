# Mesh library: point embedding with and without the grid locator.
add_executable(bench_point_locator bench_point_locator.cpp)
target_link_libraries(bench_point_locator PRIVATE SoftAfford::sdk benchmark::benchmark_main)
