#include "angle_feature.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "softafford/config_error.hpp"
#include "softafford/feature_support.hpp"

namespace softafford::angle {
namespace {

constexpr double kCoincident = 1e-12;  // m: a leg shorter than this has no direction
constexpr double kCollinear = 1e-8;    // sin(angle) below this: radians has no derivative

const char* formName(AngleFeature::Form form) {
  switch (form) {
    case AngleFeature::Form::Dot:
      return "dot";
    case AngleFeature::Form::Cosine:
      return "cosine";
    case AngleFeature::Form::Radians:
      return "radians";
  }
  return "?";
}

/// |a x b| for 2D or 3D vectors.
double crossNorm(const Vector& a, const Vector& b) {
  if (a.size() == 2) return std::abs(a[0] * b[1] - a[1] * b[0]);
  return Vector3(a[0], a[1], a[2]).cross(Vector3(b[0], b[1], b[2])).norm();
}

constexpr auto kForms = choiceTable<AngleFeature::Form>({
    {"dot", AngleFeature::Form::Dot},
    {"cosine", AngleFeature::Form::Cosine},
    {"radians", AngleFeature::Form::Radians},
});

}  // namespace

std::shared_ptr<const ParameterSchema> angleSchema() {
  auto schema = std::make_shared<ParameterSchema>();
  schema->intList("markers")
      .defaultValue(std::vector<int>{0, 1, 2})
      .doc("[vertex s1, s2, s3], as positions in the pipeline's `markers:` list");
  schema->choice("form", kForms, AngleFeature::Form::Dot)
      .doc("dot: (s2-s1).(s3-s1) in m^2 (eq. 31); cosine: of the angle; radians: the angle");
  schema->real("target").optional().doc(
      "absolute target of component 0, in the form's unit (m^2, 1 or rad); when absent, the "
      "initial value + target_offset");
  schema->real("target_offset")
      .defaultValue(0.0)
      .doc("target of component 0 relative to its initial value (form's unit)");
  schema->boolean("keep_lengths")
      .defaultValue(false)
      .doc("add both leg lengths |s2-s1|, |s3-s1| (m) as components, target their initial values");
  schema->real("length_weight")
      .defaultValue(1e3)
      .min(0.0)
      .doc("weight omega of each leg length when `weights` has one entry (setup.md: 1e3)");
  schema->realVector("weights", 1, -1)
      .defaultValue(std::vector<double>{1.0})
      .min(0.0)
      .doc(
          "diagonal of Q: one value for component 0 (lengths get length_weight), or one per "
          "component");
  return schema;
}

AngleFeature::AngleFeature(const Value& params, const PluginContext& context)
    : params_(params),
      name_(context.plugin_name.empty() ? "angle" : context.plugin_name),
      keep_lengths_(params.getBool("keep_lengths")) {
  form_ = kForms.read(params, "form", name_);
  if (params.has("target")) {
    const double target = params.getReal("target");
    if (form_ == Form::Cosine && !(target >= -1.0 && target <= 1.0)) {
      throw params.errorAt(
          "target", "a cosine target must lie in [-1, 1], got " + std::to_string(target), name_);
    }
    if (form_ == Form::Radians && !(target >= 0.0 && target <= std::numbers::pi)) {
      throw params.errorAt("target",
                           "an angle target must lie in [0, pi] rad (the angle is unsigned), got " +
                               std::to_string(target),
                           name_);
    }
    if (params.getReal("target_offset") != 0.0) {
      throw params.errorAt("target_offset",
                           "give either `target` (absolute) or `target_offset`, not both", name_);
    }
  }
}

void AngleFeature::configure(int dimension, int marker_count) {
  checkFeatureDimension(params_, dimension, name_);
  const std::vector<int> markers =
      checkFeatureMarkers(params_, "markers", 3, 3, marker_count, name_);
  dimension_ = dimension;
  marker_count_ = marker_count;
  vertex_ = markers[0];
  end_a_ = markers[1];
  end_b_ = markers[2];
  weights_ =
      expandFeatureWeights(params_, "weights", 1, size(), params_.getReal("length_weight"), name_);
  reference_.resize(0);
}

std::vector<std::string> AngleFeature::componentNames() const {
  std::vector<std::string> names{form_ == Form::Radians ? "angle" : formName(form_)};
  if (keep_lengths_) {
    names.push_back("leg" + std::to_string(end_a_));
    names.push_back("leg" + std::to_string(end_b_));
  }
  return names;
}

void AngleFeature::requireConfigured() const {
  if (dimension_ == 0) throw RuntimeFault(name_ + ": used before configure()");
}

AngleFeature::Legs AngleFeature::legs(const Vector& s) const {
  requireConfigured();
  checkMarkerVector(s, dimension_, marker_count_, name_);
  Legs legs;
  const Vector vertex = markerPosition(s, dimension_, vertex_);
  legs.a = markerPosition(s, dimension_, end_a_) - vertex;
  legs.b = markerPosition(s, dimension_, end_b_) - vertex;
  legs.length_a = legs.a.norm();
  legs.length_b = legs.b.norm();
  return legs;
}

void AngleFeature::requireLegs(const Legs& legs, const char* what) const {
  if (legs.length_a >= kCoincident && legs.length_b >= kCoincident) return;
  const bool first = legs.length_a < kCoincident;
  throw RuntimeFault(name_ + ": " + what + ": marker " + std::to_string(first ? end_a_ : end_b_) +
                     " coincides with the vertex marker " + std::to_string(vertex_) +
                     " (leg length " + std::to_string(first ? legs.length_a : legs.length_b) +
                     " m), so the angle is undefined");
}

double AngleFeature::angleValue(const Legs& legs) const {
  switch (form_) {
    case Form::Dot:
      return legs.a.dot(legs.b);
    case Form::Cosine:
      requireLegs(legs, "cosine");
      return legs.a.dot(legs.b) / (legs.length_a * legs.length_b);
    case Form::Radians:
      requireLegs(legs, "radians");
      return std::atan2(crossNorm(legs.a, legs.b), legs.a.dot(legs.b));
  }
  return 0.0;
}

Vector AngleFeature::value(const Vector& s) const {
  const Legs l = legs(s);
  Vector kappa(size());
  kappa[0] = angleValue(l);
  if (keep_lengths_) {
    kappa[1] = l.length_a;
    kappa[2] = l.length_b;
  }
  return kappa;
}

Matrix AngleFeature::jacobian(const Vector& s) const {
  const Legs l = legs(s);
  const int d = dimension_;
  // Derivatives of component 0 with respect to the legs a and b.
  Vector d_da, d_db;
  if (form_ == Form::Dot) {
    d_da = l.b;
    d_db = l.a;
  } else {
    requireLegs(l, form_ == Form::Cosine ? "cosine Jacobian" : "radians Jacobian");
    const Vector unit_a = l.a / l.length_a, unit_b = l.b / l.length_b;
    const double cosine = unit_a.dot(unit_b);
    // d cos / da = (b^ - cos a^) / |a|, d cos / db = (a^ - cos b^) / |b|.
    d_da = (unit_b - cosine * unit_a) / l.length_a;
    d_db = (unit_a - cosine * unit_b) / l.length_b;
    if (form_ == Form::Radians) {
      const double sine = crossNorm(unit_a, unit_b);
      if (sine < kCollinear) {
        throw RuntimeFault(name_ + ": radians Jacobian: the legs from vertex marker " +
                           std::to_string(vertex_) +
                           " are collinear (sin(angle) = " + std::to_string(sine) +
                           "); the unsigned angle has no derivative at 0 or pi (use form: "
                           "cosine or dot)");
      }
      d_da /= -sine;  // d angle = -d cos / sin
      d_db /= -sine;
    }
  }
  Matrix J = Matrix::Zero(size(), d * marker_count_);
  J.block(0, d * end_a_, 1, d) = d_da.transpose();
  J.block(0, d * end_b_, 1, d) = d_db.transpose();
  J.block(0, d * vertex_, 1, d) = -(d_da + d_db).transpose();
  if (keep_lengths_) {
    requireLegs(l, "leg-length Jacobian");
    const Vector unit_a = l.a / l.length_a, unit_b = l.b / l.length_b;
    J.block(1, d * end_a_, 1, d) = unit_a.transpose();
    J.block(1, d * vertex_, 1, d) = -unit_a.transpose();
    J.block(2, d * end_b_, 1, d) = unit_b.transpose();
    J.block(2, d * vertex_, 1, d) = -unit_b.transpose();
  }
  return J;
}

void AngleFeature::setReference(const Vector& s0) {
  requireConfigured();
  checkMarkerVector(s0, dimension_, marker_count_, name_);
  reference_ = s0;
}

Vector AngleFeature::target() const {
  if (reference_.size() == 0)
    throw RuntimeFault(name_ +
                       ": the target needs the initial marker positions; call "
                       "setReference(s0) first (FeatureStack::target(s0) does)");
  const Vector initial = value(reference_);
  Vector kappa_target = initial;
  if (params_.has("target")) {
    kappa_target[0] = params_.getReal("target");
  } else {
    kappa_target[0] = initial[0] + params_.getReal("target_offset");
    const double lo = form_ == Form::Cosine ? -1.0 : 0.0;
    const double hi = form_ == Form::Cosine ? 1.0 : std::numbers::pi;
    if (form_ != Form::Dot && !(kappa_target[0] >= lo && kappa_target[0] <= hi)) {
      throw params_.errorAt("target_offset",
                            std::string("initial ") + formName(form_) + " " +
                                std::to_string(initial[0]) + " + target_offset gives " +
                                std::to_string(kappa_target[0]) + ", outside [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]",
                            name_);
    }
  }
  return kappa_target;
}

}  // namespace softafford::angle
