# Configuration loading: YAML maps with many keys (issue 16: was quadratic in the key count).
add_executable(bench_yaml_keys bench_yaml_keys.cpp)
target_link_libraries(bench_yaml_keys PRIVATE softafford_yaml benchmark::benchmark_main)
