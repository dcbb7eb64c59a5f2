#include "multi_point_feature.hpp"

#include <numeric>

#include "softafford/config_error.hpp"
#include "softafford/feature_support.hpp"

namespace softafford::multi_point {
namespace {

const char* const kTargetKeys[] = {"targets", "offsets", "target_file"};

}  // namespace

std::shared_ptr<const ParameterSchema> multiPointSchema() {
  auto schema = std::make_shared<ParameterSchema>();
  schema->intList("markers").optional().doc(
      "markers to control, as positions in the pipeline's `markers:` list; absent: all");
  schema->realVector("weights", 1, -1)
      .defaultValue(std::vector<double>{1.0})
      .min(0.0)
      .doc("diagonal of Q: one value for every coordinate, or one per coordinate (d*k)");
  schema->realVector("targets", 1, -1)
      .unit("m")
      .optional()
      .lengthInDimensions({ParameterSpec::kMarkersInUse})
      .doc("absolute target positions, d*k values in the order of `markers`");
  schema->realVector("offsets", 1, -1)
      .unit("m")
      .optional()
      .lengthInDimensions({1, ParameterSpec::kMarkersInUse})
      .doc("target displacements from the initial positions: d values (every marker) or d*k");
  schema->path("target_file")
      .optional()
      .doc("CSV of target positions, rows `marker,x,y(,z)` (marker: pipeline-marker position)");
  return schema;
}

MultiPointFeature::MultiPointFeature(const Value& params, const PluginContext& context)
    : params_(params), name_(context.plugin_name.empty() ? "multi_point" : context.plugin_name) {
  const char* given = nullptr;
  for (const char* key : kTargetKeys) {
    if (!params.has(key)) continue;
    if (given != nullptr) {
      throw params.errorAt(
          key,
          std::string("give one of targets, offsets, target_file; `") + given + "` is given too",
          name_);
    }
    given = key;
  }
  if (params.has("target_file")) {
    file_rows_ = readTargetCsv(params.getString("target_file"), params.at("target_file"), name_);
  }
}

void MultiPointFeature::configure(int dimension, int marker_count) {
  checkFeatureDimension(params_, dimension, name_);
  if (params_.has("markers")) {
    markers_ = checkFeatureMarkers(params_, "markers", 1, -1, marker_count, name_);
  } else {
    if (marker_count < 1) {
      throw params_.error("the pipeline has no markers (top-level `markers:` is empty)", name_);
    }
    markers_.resize(marker_count);
    std::iota(markers_.begin(), markers_.end(), 0);
  }
  dimension_ = dimension;
  marker_count_ = marker_count;
  const int o = size();
  weights_ = expandFeatureWeights(params_, "weights", o, o, 0.0, name_);
  // The lengths of targets (d*k) and offsets (d or d*k) are declared in the schema
  // (lengthInDimensions) and checked by the core before configure().
  if (params_.has("target_file")) {
    file_targets_ =
        targetsInMarkerOrder(file_rows_, markers_, dimension, params_.getString("target_file"),
                             params_.at("target_file"), name_);
  }
  reference_.resize(0);
}

std::vector<std::string> MultiPointFeature::componentNames() const {
  static const char* const axes[] = {"_x", "_y", "_z"};
  std::vector<std::string> names;
  for (int m : markers_) {
    for (int k = 0; k < dimension_; ++k) names.push_back("m" + std::to_string(m) + axes[k]);
  }
  return names;
}

void MultiPointFeature::requireConfigured() const {
  if (dimension_ == 0) throw RuntimeFault(name_ + ": used before configure()");
}

Vector MultiPointFeature::value(const Vector& s) const {
  requireConfigured();
  checkMarkerVector(s, dimension_, marker_count_, name_);
  Vector kappa(size());
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    kappa.segment(dimension_ * static_cast<Index>(i), dimension_) =
        markerPosition(s, dimension_, markers_[i]);
  }
  return kappa;
}

Matrix MultiPointFeature::jacobian(const Vector& s) const {
  requireConfigured();
  checkMarkerVector(s, dimension_, marker_count_, name_);
  Matrix J = Matrix::Zero(size(), dimension_ * marker_count_);
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    J.block(dimension_ * static_cast<Index>(i), dimension_ * markers_[i], dimension_, dimension_)
        .setIdentity();
  }
  return J;
}

void MultiPointFeature::setReference(const Vector& s0) {
  requireConfigured();
  checkMarkerVector(s0, dimension_, marker_count_, name_);
  reference_ = s0;
}

Vector MultiPointFeature::target() const {
  if (reference_.size() == 0)
    throw RuntimeFault(name_ +
                       ": the target needs the initial marker positions; call "
                       "setReference(s0) first (FeatureStack::target(s0) does)");
  const Vector initial = value(reference_);
  if (params_.has("targets")) return params_.getVector("targets");
  if (params_.has("target_file")) return file_targets_;
  if (params_.has("offsets")) {
    const Vector offsets = params_.getVector("offsets");
    if (offsets.size() == initial.size()) return initial + offsets;
    return initial + offsets.replicate(static_cast<Index>(markers_.size()), 1);
  }
  return initial;
}

bool MultiPointFeature::targetMarkerPositions(Vector& positions, std::vector<bool>& used) const {
  const Vector kappa_target = target();
  if (positions.size() != reference_.size()) positions = reference_;
  used.assign(static_cast<std::size_t>(marker_count_), false);
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    positions.segment(dimension_ * markers_[i], dimension_) =
        kappa_target.segment(dimension_ * static_cast<Index>(i), dimension_);
    used[static_cast<std::size_t>(markers_[i])] = true;
  }
  return true;
}

}  // namespace softafford::multi_point
