# `multi_point` feature: the chosen markers' positions, stacked (bench kappa in R^12, eq. 32).
add_library(softafford_multi_point_impl STATIC src/multi_point_feature.cpp src/target_csv.cpp)
target_link_libraries(softafford_multi_point_impl PUBLIC SoftAfford::sdk)
target_include_directories(softafford_multi_point_impl PUBLIC src)
softafford_add_plugin(multi_point SOURCES src/plugin.cpp LIBRARIES softafford_multi_point_impl)
# Keep the implementation's symbols out of the plugin's dynamic symbol table.
set_target_properties(softafford_multi_point_impl PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
