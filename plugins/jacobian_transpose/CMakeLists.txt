# `jacobian_transpose` controller: the authors' gradient law a = -gain dt J^T dL/ds, saturated.
add_library(softafford_jacobian_transpose_impl STATIC src/jacobian_transpose.cpp)
target_link_libraries(softafford_jacobian_transpose_impl PUBLIC SoftAfford::sdk)
target_include_directories(softafford_jacobian_transpose_impl PUBLIC src)
softafford_add_plugin(jacobian_transpose SOURCES src/plugin.cpp
                      LIBRARIES softafford_jacobian_transpose_impl)
