# The qualisys sensor: parse cost of a Data packet, the cost of latest() while the reader
# thread streams from the fake QTM server, and the frame rate the client sustains.
add_executable(bench_qualisys bench_qualisys.cpp ${PROJECT_SOURCE_DIR}/plugins/qualisys/tests/fake_qtm.cpp)
target_include_directories(bench_qualisys PRIVATE ${PROJECT_SOURCE_DIR}/plugins/qualisys/tests)
target_link_libraries(bench_qualisys PRIVATE softafford_qualisys_impl softafford_core
                      benchmark::benchmark_main)
