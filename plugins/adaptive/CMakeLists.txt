# `adaptive` controller: the paper's model-free baseline (Broyden-style online estimate of the
# marker-action Jacobian, law -gain J^T dL/ds), as a library independent of the plugin
# interface; the Controller plugin (requiresModel() false) comes next, see README.md.
add_library(softafford_adaptive_impl STATIC src/adaptive_baseline.cpp src/broyden_estimator.cpp)
target_link_libraries(softafford_adaptive_impl PUBLIC SoftAfford::sdk)
target_include_directories(softafford_adaptive_impl PUBLIC src)
set_target_properties(softafford_adaptive_impl PROPERTIES POSITION_INDEPENDENT_CODE ON)
# tests/ (GoogleTest) is added by tests/CMakeLists.txt as the test group of this plugin.
