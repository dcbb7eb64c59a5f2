#include "minkowski_sets.hpp"

#include "action_set_support.hpp"
#include "manipulability.hpp"

namespace softafford::minkowski {

ConvexSet mappedHull(const ConvexSet& hull, const Matrix& M) {
  std::vector<Vector> image;
  image.reserve(hull.vertices.size());
  for (const Vector& v : hull.vertices) image.push_back(M * v);
  return convexHull(image, static_cast<int>(M.rows()));
}

ConvexSet minkowskiSumOf(const std::vector<ConvexSet>& sets, PolygonSum method) {
  ConvexSet total = sets.front();
  for (std::size_t j = 1; j < sets.size(); ++j) total = minkowskiSum(total, sets[j], method);
  return total;
}

std::vector<ConvexSet> actionSetHulls(const AffordanceQuery& query,
                                      const MinkowskiOptions& options) {
  const std::vector<Vector> directions = sampleDirections(query.dimension, options.vertices);
  std::vector<ConvexSet> hulls;
  for (const ActionSet& set : query.action_sets)
    hulls.push_back(convexHull(supportPoints(set, directions), query.dimension));
  return hulls;
}

ManipulabilitySets manipulabilitySets(const AffordanceQuery& q, const MinkowskiOptions& options) {
  const int d = q.dimension, e = checkedMarkerCount(q);
  const Vector g = -2.0 * q.weights.cwiseProduct(q.kappa - q.kappa_target);
  const Vector w = q.dkappa_ds.transpose() * g;
  const std::vector<ConvexSet> hulls = actionSetHulls(q, options);
  ManipulabilitySets sets;
  sets.dimension = d;
  for (const ConvexSet& hull : hulls) sets.action_sets.push_back(hull.vertices);
  for (int i = 0; i < e; ++i) {
    MarkerManipulabilitySets marker;
    std::vector<ConvexSet> mapped;
    for (std::size_t j = 0; j < hulls.size(); ++j) {
      mapped.push_back(mappedHull(hulls[j], markerBlock(q.marker_jacobians[j], i, d)));
      marker.contact_sets.push_back(mapped.back().vertices);
      marker.contact_measures.push_back(mapped.back().measure);
    }
    const ConvexSet sum = minkowskiSumOf(mapped, options.polygon_sum);
    marker.sum = sum.vertices;
    marker.sum_measure = sum.measure;
    marker.direction = w.segment(d * i, d);
    const double norm = marker.direction.norm();
    marker.reach = norm > 0.0 ? supportValue(sum, marker.direction / norm) : 0.0;
    sets.markers.push_back(std::move(marker));
  }
  return sets;
}

}  // namespace softafford::minkowski
