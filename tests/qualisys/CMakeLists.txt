# The qualisys sensor plugin: its packet and label parsers (a malformed-packet corpus), and
# the source against the fake QTM server of tests/fakes on 127.0.0.1.
include(GoogleTest)
find_package(Threads REQUIRED)

add_library(softafford_fake_qtm STATIC ../fakes/fake_qtm.cpp)
target_include_directories(softafford_fake_qtm PUBLIC ../fakes)
target_link_libraries(softafford_fake_qtm PUBLIC Threads::Threads)

add_executable(qualisys_parser_test qtm_packet_test.cpp qtm_labels_test.cpp)
target_link_libraries(qualisys_parser_test PRIVATE softafford_qualisys_parser softafford_fake_qtm
                      GTest::gtest_main)
gtest_discover_tests(qualisys_parser_test TEST_PREFIX "qualisys." DISCOVERY_TIMEOUT 60)

add_executable(qualisys_source_test qualisys_source_test.cpp)
target_link_libraries(qualisys_source_test PRIVATE softafford_qualisys_impl softafford_fake_qtm
                      softafford_core GTest::gtest_main)
gtest_discover_tests(qualisys_source_test TEST_PREFIX "qualisys." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120)
