# Scoring one contact pair / triple with the minkowski metric (minkowski_bench.cpp).
add_executable(minkowski_bench minkowski_bench.cpp)
target_link_libraries(minkowski_bench PRIVATE softafford_minkowski_impl benchmark::benchmark)
