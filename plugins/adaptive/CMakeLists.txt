# `adaptive` controller: the paper's model-free baseline (Broyden-style online estimate of the
# marker-action Jacobian, law -gain J^T dL/ds). The library is independent of the plugin
# interface; the plugin (requiresModel() false) wraps it.
add_library(softafford_adaptive_impl STATIC src/adaptive_baseline.cpp src/broyden_estimator.cpp
                                            src/adaptive_controller.cpp)
target_link_libraries(softafford_adaptive_impl PUBLIC SoftAfford::sdk)
target_include_directories(softafford_adaptive_impl PUBLIC src)
set_target_properties(softafford_adaptive_impl PROPERTIES POSITION_INDEPENDENT_CODE ON)
softafford_add_plugin(adaptive SOURCES src/plugin.cpp LIBRARIES softafford_adaptive_impl)
# tests/ (GoogleTest) is added by tests/CMakeLists.txt as the test group of this plugin.
