// The mapped and aggregated K-vertex sets of the `minkowski` metric (paper eqs. 23, 28):
// shared by its scores (minkowski_evaluation.cpp) and its figures' data (manipulabilitySets).
#pragma once

#include <vector>

#include "convex_sets.hpp"
#include "minkowski_evaluation.hpp"
#include "softafford/affordance_metric.hpp"
#include "softafford/manipulability_sets.hpp"

namespace softafford::minkowski {

/// The hull of M P for a hull P in R^d and M (out x d). Only P's vertices are mapped, but the
/// hull is taken again: rounding can dent a mapped polygon, and CGAL's Minkowski sum needs
/// simple polygons.
ConvexSet mappedHull(const ConvexSet& hull, const Matrix& M);

/// sets[0] ⊕ sets[1] ⊕ ... (at least one set).
ConvexSet minkowskiSumOf(const std::vector<ConvexSet>& sets, PolygonSum method);

/// The K-vertex approximations P_j of the query's action sets (options.vertices directions).
std::vector<ConvexSet> actionSetHulls(const AffordanceQuery& query,
                                      const MinkowskiOptions& options);

/// Per marker i: H_ij = J_ij P_j, their Minkowski sum, the direction w_i and the sum's reach
/// along it (softafford/manipulability_sets.hpp). Throws RuntimeFault when the query's sizes
/// do not fit (as evaluate()).
ManipulabilitySets manipulabilitySets(const AffordanceQuery& query,
                                      const MinkowskiOptions& options);

}  // namespace softafford::minkowski
