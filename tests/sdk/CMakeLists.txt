# SDK pieces shared by the plugins: typed choices, the material / time-step / gravity
# parameters of models, the contact check, the line search, feature targets.

add_executable(test_sdk_shared test_choice_table.cpp test_model_parameters.cpp
                               test_contact_nodes.cpp test_line_search.cpp
                               test_feature_target.cpp)
target_link_libraries(test_sdk_shared PRIVATE softafford_yaml GTest::gtest_main)
softafford_gtest_discover_tests(test_sdk_shared)
