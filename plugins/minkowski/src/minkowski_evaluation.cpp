#include "minkowski_evaluation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "action_set_support.hpp"
#include "convex_sets.hpp"
#include "manipulability.hpp"
#include "minkowski_sets.hpp"
#include "softafford/config_error.hpp"

namespace softafford::minkowski {
namespace {

[[noreturn]] void misfit(const std::string& what) {
  throw RuntimeFault("minkowski: the affordance query does not fit: " + what);
}

std::string shape(const Matrix& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

}  // namespace

int checkedMarkerCount(const AffordanceQuery& q) {
  const int d = q.dimension;
  if (d != 2 && d != 3) misfit("dimension " + std::to_string(d) + ", expected 2 or 3");
  const std::size_t l = q.marker_jacobians.size();
  if (l == 0) misfit("no contacts");
  if (q.action_sets.size() != l)
    misfit(std::to_string(q.action_sets.size()) + " action sets for " + std::to_string(l) +
           " contacts");
  const Index rows = q.marker_jacobians.front().rows();
  if (rows == 0 || rows % d != 0) misfit("marker Jacobian rows " + std::to_string(rows));
  for (const Matrix& J : q.marker_jacobians)
    if (J.rows() != rows || J.cols() != d)
      misfit("a marker Jacobian is " + shape(J) + ", expected " + std::to_string(rows) + " x " +
             std::to_string(d));
  const Index o = q.kappa.size();
  if (o == 0 || q.dkappa_ds.rows() != o || q.dkappa_ds.cols() != rows)
    misfit("dkappa/ds is " + shape(q.dkappa_ds) + ", expected " + std::to_string(o) + " x " +
           std::to_string(rows));
  if (q.kappa_target.size() != o || q.weights.size() != o)
    misfit("kappa* has " + std::to_string(q.kappa_target.size()) + " and the weights " +
           std::to_string(q.weights.size()) + " components, kappa " + std::to_string(o));
  for (const ActionSet& set : q.action_sets)
    for (const Vector& n : set.halfspace_normals)
      if (n.size() != d)
        misfit("a half-space normal has " + std::to_string(n.size()) + " components, expected " +
               std::to_string(d));
  return static_cast<int>(rows / d);
}

MinkowskiEvaluation evaluate(const AffordanceQuery& q, const MinkowskiOptions& options,
                             bool with_polygon) {
  const int d = q.dimension, e = checkedMarkerCount(q);
  const int l = static_cast<int>(q.marker_jacobians.size());
  const Index o = q.kappa.size();
  with_polygon = with_polygon || options.affordance == AffordanceSource::Polygon;
  MinkowskiEvaluation result;

  // Delta L_m = max_u g^T dkappa/ds sum_j J_j u_j = sum_j h_{G_j}(c_j).
  const Vector g = -2.0 * q.weights.cwiseProduct(q.kappa - q.kappa_target);
  const Vector w = q.dkappa_ds.transpose() * g;  // marker-space direction, (d*e)
  std::vector<Vector> c(l);
  for (int j = 0; j < l; ++j) {
    c[j] = q.marker_jacobians[j].transpose() * w;
    result.per_contact.push_back(supportValue(q.action_sets[j], c[j]));
    result.support += result.per_contact.back();
  }
  result.manipulability.resize(e, l);
  for (int i = 0; i < e; ++i)
    for (int j = 0; j < l; ++j)
      result.manipulability(i, j) = manipulability(markerBlock(q.marker_jacobians[j], i, d));

  const bool per_marker_polygon = with_polygon && o > 3;
  if (!options.area_metric && !with_polygon) return result;

  const std::vector<Vector> directions = sampleDirections(d, options.vertices);
  std::vector<std::vector<Vector>> points(l);
  std::vector<ConvexSet> hulls(l);
  for (int j = 0; j < l; ++j) {
    points[j] = supportPoints(q.action_sets[j], directions);
    hulls[j] = convexHull(points[j], d);
  }

  if (options.area_metric || per_marker_polygon) {
    double area = 0.0, per_marker = 0.0;
    for (int i = 0; i < e; ++i) {
      std::vector<ConvexSet> mapped;
      for (int j = 0; j < l; ++j)
        mapped.push_back(mappedHull(hulls[j], markerBlock(q.marker_jacobians[j], i, d)));
      const ConvexSet aggregated = minkowskiSumOf(mapped, options.polygon_sum);
      result.marker_areas.push_back(aggregated.measure);
      area += aggregated.measure;
      if (per_marker_polygon) per_marker += supportValue(aggregated, w.segment(d * i, d));
    }
    if (options.area_metric) result.area_metric = area;
    if (per_marker_polygon) result.polygon = per_marker;
  }

  if (with_polygon && o <= 3) {
    std::vector<ConvexSet> mapped;
    for (int j = 0; j < l; ++j)
      mapped.push_back(mappedHull(hulls[j], q.dkappa_ds * q.marker_jacobians[j]));
    result.polygon = supportValue(minkowskiSumOf(mapped, options.polygon_sum), g);
  }
  if (with_polygon && d == 2) {
    result.polygon_gap_bound = 0.0;
    for (int j = 0; j < l; ++j)
      result.polygon_gap_bound += c[j].norm() * supportGapBound2(points[j]);
  }
  return result;
}

}  // namespace softafford::minkowski
