#include "polygon_area_feature.hpp"

#include <Eigen/Geometry>
#include <softafford/config_error.hpp>
#include <softafford/feature_support.hpp>

namespace example {

using softafford::markerPosition;
using softafford::Matrix;
using softafford::Vector;
using softafford::Vector3;

namespace {
// `target` (m^2, signed in 2D: any number) or `target_factor` times the initial area.
const softafford::FeatureTargetKeys kTargetKeys{"area", "m^2"};
}  // namespace

std::shared_ptr<const softafford::ParameterSchema> polygonAreaSchema() {
  auto schema = std::make_shared<softafford::ParameterSchema>();
  schema->intList("markers").required().doc(
      "polygon corners in order, as positions in the pipeline's `markers:` list (>= 3)");
  softafford::addFeatureTargetParameters(*schema, kTargetKeys);
  schema->realVector("weights", 1, 1)
      .defaultValue(std::vector<double>{1.0})
      .min(0.0)
      .doc("weight of the area in Q");
  return schema;
}

PolygonAreaFeature::PolygonAreaFeature(const softafford::Value& params,
                                       const softafford::PluginContext& context)
    : params_(params), name_(context.plugin_name.empty() ? "polygon_area" : context.plugin_name) {
  softafford::checkFeatureTarget(params_, kTargetKeys, name_);
}

void PolygonAreaFeature::configure(int dimension, int marker_count) {
  softafford::checkFeatureDimension(params_, dimension, name_);
  polygon_ = softafford::checkFeatureMarkers(params_, "markers", 3, -1, marker_count, name_);
  weights_ = softafford::expandFeatureWeights(params_, "weights", 1, 1, 0.0, name_);
  dimension_ = dimension;
  marker_count_ = marker_count;
}

Vector3 PolygonAreaFeature::vectorArea(const Vector& s) const {
  Vector3 area = Vector3::Zero();
  const std::size_t n = polygon_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3 a = markerPosition(s, 3, polygon_[i]);
    const Vector3 b = markerPosition(s, 3, polygon_[(i + 1) % n]);
    area += 0.5 * a.cross(b);
  }
  return area;
}

Vector PolygonAreaFeature::value(const Vector& s) const {
  softafford::checkMarkerVector(s, dimension_, marker_count_, name_);
  if (dimension_ == 3) return Vector::Constant(1, vectorArea(s).norm());
  double area = 0.0;
  const std::size_t n = polygon_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = markerPosition(s, 2, polygon_[i]);
    const auto b = markerPosition(s, 2, polygon_[(i + 1) % n]);
    area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
  }
  return Vector::Constant(1, area);
}

Matrix PolygonAreaFeature::jacobian(const Vector& s) const {
  softafford::checkMarkerVector(s, dimension_, marker_count_, name_);
  const int d = dimension_;
  const std::size_t n = polygon_.size();
  Matrix J = Matrix::Zero(1, d * marker_count_);
  Vector3 unit_normal = Vector3::Zero();
  if (d == 3) {
    const Vector3 area = vectorArea(s);
    if (area.norm() < 1e-14) {
      throw softafford::RuntimeFault(name_ + ": the polygon's area is 0 (" +
                                     std::to_string(area.norm()) +
                                     " m^2); its derivative is undefined there");
    }
    unit_normal = area.normalized();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vector previous = markerPosition(s, d, polygon_[(i + n - 1) % n]);
    const Vector next = markerPosition(s, d, polygon_[(i + 1) % n]);
    auto row = J.block(0, d * polygon_[i], 1, d);
    if (d == 2) {
      row(0, 0) = 0.5 * (next[1] - previous[1]);  // dA/dx_i
      row(0, 1) = 0.5 * (previous[0] - next[0]);  // dA/dy_i
    } else {
      // Moving s_i by w changes V by 1/2 (p x w - q x w) (p, q: previous and next corner), so
      // |V| changes by V^ . that = w . 1/2 (V^ x p - V^ x q), V^ = V / |V|.
      const Vector3 p(previous[0], previous[1], previous[2]), q(next[0], next[1], next[2]);
      row = (0.5 * (unit_normal.cross(p) - unit_normal.cross(q))).transpose();
    }
  }
  return J;
}

void PolygonAreaFeature::setReference(const Vector& s0) {
  initial_area_ = value(s0)[0];  // value() checks s0
}

Vector PolygonAreaFeature::target() const {
  if (!params_.has("target") && !initial_area_)
    throw softafford::RuntimeFault(name_ + ": target() needs setReference(s0) first");
  return Vector::Constant(1, softafford::featureTarget(params_, initial_area_.value_or(0.0)));
}

}  // namespace example
