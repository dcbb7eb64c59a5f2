// Convex hulls, Minkowski sums and sizes of convex sets in R^1, R^2 and R^3, as vertex lists
// of plain Eigen vectors. The only CGAL user of the project is convex_sets_cgal.cpp (CGAL
// costs about 28 s per translation unit): nothing else includes CGAL.
#pragma once

#include <vector>

#include "softafford/types.hpp"

namespace softafford::minkowski {

/// The convex hull of a finite point set in R^dimension (dimension 1, 2 or 3).
struct ConvexSet {
  int dimension = 2;
  /// The hull's vertices: R^1 the two ends; R^2 counter-clockwise; R^3 in no order. A
  /// lower-dimensional hull (collinear or coplanar points) keeps its own extreme points.
  std::vector<Vector> vertices;
  /// Length (R^1), area (R^2) or volume (R^3), in the unit of the coordinates to that power;
  /// 0 for a lower-dimensional hull.
  double measure = 0.0;
};

/// The convex hull of `points` (each of size `dimension`; at least one point). Points are
/// collinear / coplanar when their spread (standard deviation) across the line / plane is
/// below 1e-6 of the largest spread. Throws std::invalid_argument for no points or a wrong size.
ConvexSet convexHull(const std::vector<Vector>& points, int dimension);

/// How two full-dimensional convex polygons are added.
enum class PolygonSum {
  Merge,  ///< the linear-time merge of the edge sequences by angle (convex_polygon_merge.cpp)
  Cgal,   ///< CGAL::minkowski_sum_2 with an exact kernel (reduced convolution), re-hulled
};

/// The Minkowski sum a ⊕ b = {x + y} (same dimension). R^2 with two full-dimensional
/// polygons: by `method`; otherwise the hull of all vertex sums (R^3: CGAL::convex_hull_3).
ConvexSet minkowskiSum(const ConvexSet& a, const ConvexSet& b,
                       PolygonSum method = PolygonSum::Merge);

/// Two full-dimensional convex polygons (counter-clockwise, no repeated vertex) added by
/// merging their edges by angle: at most |a| + |b| vertices, O(|a| + |b|) (paper Theorem 1).
ConvexSet mergePolygons(const ConvexSet& a, const ConvexSet& b);

/// max over the set of direction . x (the support function of the hull).
double supportValue(const ConvexSet& set, const Vector& direction);

}  // namespace softafford::minkowski
