# `angle` feature: the angle at a vertex marker (eq. 31), as dot product, cosine or radians.
add_library(softafford_angle_impl STATIC src/angle_feature.cpp)
target_link_libraries(softafford_angle_impl PUBLIC SoftAfford::sdk)
target_include_directories(softafford_angle_impl PUBLIC src)
softafford_add_plugin(angle SOURCES src/plugin.cpp LIBRARIES softafford_angle_impl)
# Keep the implementation's symbols out of the plugin's dynamic symbol table.
set_target_properties(softafford_angle_impl PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
