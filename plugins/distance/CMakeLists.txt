# `distance` feature: |s2 - s1|, with optional deviation from the initial line (eq. 33).
add_library(softafford_distance_impl STATIC src/distance_feature.cpp)
target_link_libraries(softafford_distance_impl PUBLIC SoftAfford::sdk)
target_include_directories(softafford_distance_impl PUBLIC src)
softafford_add_plugin(distance SOURCES src/plugin.cpp LIBRARIES softafford_distance_impl)
# Keep the implementation's symbols out of the plugin's dynamic symbol table.
set_target_properties(softafford_distance_impl PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
