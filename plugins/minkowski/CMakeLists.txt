# `minkowski` affordance metric (paper Sec. III-C, eqs. 20-29): exact support functions of
# the action sets, K-vertex approximations aggregated by Minkowski sums (CGAL), the area
# metric. See docs/plugins/minkowski.md. CGAL is confined to src/convex_sets_cgal.cpp (about
# 28 s to compile); nothing else includes it.
find_package(CGAL REQUIRED)
# Convex sets (convex_sets.hpp): the CGAL translation unit and the CGAL-free polygon merge.
add_library(softafford_minkowski_geometry STATIC src/convex_sets_cgal.cpp
            src/convex_polygon_merge.cpp)
target_link_libraries(softafford_minkowski_geometry PUBLIC SoftAfford::sdk PRIVATE CGAL::CGAL)
# Under UBSan, CGAL's arrangement iterators (used by minkowski_sum_2) report downcasts of
# Arr_face to its derived Face as invalid (a known false positive: CGAL/cgal#9140, open; the
# object is of the derived type, the check cannot see it): no vptr check in this one file.
if(SOFTAFFORD_SANITIZE)
  set_source_files_properties(src/convex_sets_cgal.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
add_library(softafford_minkowski_impl STATIC
  src/action_set_support.cpp
  src/manipulability.cpp
  src/minkowski_evaluation.cpp
  src/minkowski_metric.cpp
  src/minkowski_sets.cpp)
target_link_libraries(softafford_minkowski_impl PUBLIC SoftAfford::sdk softafford_minkowski_geometry)
target_include_directories(softafford_minkowski_impl PUBLIC src)
set_target_properties(softafford_minkowski_impl softafford_minkowski_geometry PROPERTIES
                      POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
softafford_add_plugin(minkowski SOURCES src/plugin.cpp LIBRARIES softafford_minkowski_impl)
# tests/ (GoogleTest) is added by tests/CMakeLists.txt as the test group of this plugin.
