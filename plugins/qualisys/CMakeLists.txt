# Qualisys motion capture (QTM RT over TCP). Standalone Asio (header-only, libasio-dev).
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
find_package(Threads REQUIRED)
# The bounds-checked packet and label parsers alone: no sockets (the fuzz targets link this).
add_library(softafford_qualisys_parser STATIC src/qtm_packet.cpp src/qtm_labels.cpp)
target_include_directories(softafford_qualisys_parser PUBLIC src)
set_target_properties(softafford_qualisys_parser PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(softafford_qualisys_impl STATIC
  src/marker_association.cpp
  src/qtm_connection.cpp
  src/qualisys_schema.cpp
  src/qualisys_source.cpp)
target_link_libraries(softafford_qualisys_impl PUBLIC softafford_qualisys_parser SoftAfford::sdk
                      Threads::Threads)
target_include_directories(softafford_qualisys_impl PUBLIC src PRIVATE ${ASIO_INCLUDE_DIR})
target_compile_definitions(softafford_qualisys_impl PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
softafford_add_plugin(qualisys SOURCES src/plugin.cpp LIBRARIES softafford_qualisys_impl)

# libFuzzer target for the parsers: built in the project's fuzz configuration
# (-DSOFTAFFORD_FUZZ=ON with clang, top-level CMakeLists.txt), then
# build-fuzz/bin/fuzz_qtm_packet -max_total_time=60 (scripts/fuzz qtm_packet: seeds in
# fuzz/corpus, written by fuzz/make_corpus.py; the normal build replays them, ctest
# fuzz.replay.qtm_packet).
if(SOFTAFFORD_FUZZ)
  add_executable(fuzz_qtm_packet fuzz/fuzz_qtm_packet.cpp)
  target_link_options(fuzz_qtm_packet PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_qtm_packet PRIVATE softafford_qualisys_parser)
endif()
