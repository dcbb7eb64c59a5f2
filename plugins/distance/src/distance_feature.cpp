#include "distance_feature.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "softafford/config_error.hpp"
#include "softafford/feature_support.hpp"

namespace softafford::distance {
namespace {

constexpr double kCoincident = 1e-12;  // m: below this two markers count as one point

const FeatureTargetKeys kTargetKeys{"distance", "m", /*positive=*/true,
                                    "1.05 stretch, 1.15 pre-tension"};

/// An orthonormal basis (d x (d - 1)) of the space normal to unit vector `u`.
Matrix normalBasis(const Vector& u) {
  if (u.size() == 2) {
    Matrix n(2, 1);
    n << -u[1], u[0];  // u rotated by +90 degrees
    return n;
  }
  const Vector3 u3(u[0], u[1], u[2]);
  Index least;
  u3.cwiseAbs().minCoeff(&least);  // the coordinate axis least aligned with u
  const Vector3 e1 = u3.cross(Vector3::Unit(least)).normalized();
  const Vector3 e2 = u3.cross(e1);  // unit: u and e1 are orthonormal
  Matrix n(3, 2);
  n.col(0) = e1;
  n.col(1) = e2;
  return n;
}

}  // namespace

std::shared_ptr<const ParameterSchema> distanceSchema() {
  auto schema = std::make_shared<ParameterSchema>();
  schema->intList("markers")
      .defaultValue(std::vector<int>{0, 1})
      .doc("the two markers [s1, s2], as positions in the pipeline's `markers:` list");
  schema->realVector("weights", 1, -1)
      .defaultValue(std::vector<double>{1.0})
      .min(0.0)
      .doc(
          "diagonal of Q: one value for the distance (deviations get line_weight), or one "
          "per component");
  addFeatureTargetParameters(*schema, kTargetKeys);
  schema->boolean("line_deviation")
      .defaultValue(false)
      .doc(
          "add both markers' offsets from the line through their initial positions, target "
          "0 (pre-tension, eq. 33); 2D: signed distance, 3D: two normal-plane coordinates");
  schema->real("line_weight")
      .defaultValue(1.0)
      .min(0.0)
      .doc("weight omega of every deviation component when `weights` has one entry");
  return schema;
}

DistanceFeature::DistanceFeature(const Value& params, const PluginContext& context)
    : params_(params),
      name_(context.plugin_name.empty() ? "distance" : context.plugin_name),
      line_deviation_(params.getBool("line_deviation")) {
  checkFeatureTarget(params, kTargetKeys, name_);
}

void DistanceFeature::configure(int dimension, int marker_count) {
  checkFeatureDimension(params_, dimension, name_);
  const std::vector<int> markers =
      checkFeatureMarkers(params_, "markers", 2, 2, marker_count, name_);
  dimension_ = dimension;
  marker_count_ = marker_count;
  first_ = markers[0];
  second_ = markers[1];
  weights_ =
      expandFeatureWeights(params_, "weights", 1, size(), params_.getReal("line_weight"), name_);
  initial_distance_ = -1.0;
}

std::vector<std::string> DistanceFeature::componentNames() const {
  std::vector<std::string> names{"distance"};
  if (!line_deviation_) return names;
  for (int marker : {first_, second_}) {
    const std::string base = "dev" + std::to_string(marker);
    if (dimension_ == 2) {
      names.push_back(base);
    } else {
      names.push_back(base + "_u");
      names.push_back(base + "_v");
    }
  }
  return names;
}

void DistanceFeature::requireConfigured() const {
  if (dimension_ == 0) throw RuntimeFault(name_ + ": used before configure()");
}

void DistanceFeature::setReference(const Vector& s0) {
  requireConfigured();
  checkMarkerVector(s0, dimension_, marker_count_, name_);
  const Vector a0 =
      markerPosition(s0, dimension_, second_) - markerPosition(s0, dimension_, first_);
  initial_distance_ = a0.norm();
  if (line_deviation_ && initial_distance_ >= kCoincident) {
    line_origin_ = markerPosition(s0, dimension_, first_);
    line_normals_ = normalBasis(a0 / initial_distance_);
  }
}

void DistanceFeature::requireReference(const char* what) const {
  if (initial_distance_ < 0.0) {
    throw RuntimeFault(name_ + ": " + what +
                       " needs the initial marker positions; call setReference(s0) first "
                       "(FeatureStack::target(s0) does)");
  }
  if (initial_distance_ < kCoincident) {
    throw RuntimeFault(name_ + ": markers " + std::to_string(first_) + " and " +
                       std::to_string(second_) + " coincide in the initial state (distance " +
                       std::to_string(initial_distance_) +
                       " m); no distance target or line can be built");
  }
}

Vector DistanceFeature::value(const Vector& s) const {
  requireConfigured();
  checkMarkerVector(s, dimension_, marker_count_, name_);
  if (line_deviation_) requireReference("line_deviation");
  Vector kappa(size());
  kappa[0] =
      (markerPosition(s, dimension_, second_) - markerPosition(s, dimension_, first_)).norm();
  if (line_deviation_) {
    const int k = dimension_ - 1;
    kappa.segment(1, k) =
        line_normals_.transpose() * (markerPosition(s, dimension_, first_) - line_origin_);
    kappa.segment(1 + k, k) =
        line_normals_.transpose() * (markerPosition(s, dimension_, second_) - line_origin_);
  }
  return kappa;
}

Matrix DistanceFeature::jacobian(const Vector& s) const {
  requireConfigured();
  checkMarkerVector(s, dimension_, marker_count_, name_);
  if (line_deviation_) requireReference("line_deviation");
  const int d = dimension_;
  const Vector a = markerPosition(s, d, second_) - markerPosition(s, d, first_);
  const double length = a.norm();
  if (length < kCoincident) {
    throw RuntimeFault(name_ + ": markers " + std::to_string(first_) + " and " +
                       std::to_string(second_) + " coincide (distance " + std::to_string(length) +
                       " m); the distance has no derivative there");
  }
  Matrix J = Matrix::Zero(size(), d * marker_count_);
  const Vector unit = a / length;
  J.block(0, d * second_, 1, d) = unit.transpose();
  J.block(0, d * first_, 1, d) = -unit.transpose();
  if (line_deviation_) {
    const int k = d - 1;
    J.block(1, d * first_, k, d) = line_normals_.transpose();
    J.block(1 + k, d * second_, k, d) = line_normals_.transpose();
  }
  return J;
}

Vector DistanceFeature::target() const {
  requireConfigured();
  requireReference("the target");
  Vector kappa_target = Vector::Zero(size());
  kappa_target[0] = featureTarget(params_, initial_distance_);
  return kappa_target;
}

}  // namespace softafford::distance
