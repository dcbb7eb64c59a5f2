// The `multi_point` feature: kappa = the chosen markers' positions, stacked (paper eq. 32 and
// the bench's kappa in R^12 with four markers; the liver retraction's single control point).
//
// Components: d per marker, in the order of `markers` ("m<i>_x", "m<i>_y"(, "m<i>_z")), m.
// dkappa/ds is a constant selection matrix.
//
// Targets (at most one of these; none: hold the initial positions, those of setReference):
//   targets:     absolute positions, d*k values in the order of `markers`, m
//   offsets:     displacements from the initial positions: d values (the same for every
//                marker) or d*k, m
//   target_file: a CSV file of target positions (format in target_csv.hpp)
// targetMarkerPositions() reports the same positions, for marker RMSE.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "softafford/feature_descriptor.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"
#include "target_csv.hpp"

namespace softafford::multi_point {

/// Parameters: markers (absent: every pipeline marker), weights, targets, offsets, target_file.
std::shared_ptr<const ParameterSchema> multiPointSchema();

class MultiPointFeature : public FeatureDescriptor {
 public:
  /// `params` validated against multiPointSchema(). Reads target_file now; throws
  /// ConfigError for more than one target source or a bad CSV (at the file's line).
  MultiPointFeature(const Value& params, const PluginContext& context);

  void configure(int dimension, int marker_count) override;
  int size() const override { return dimension_ * static_cast<int>(markers_.size()); }
  std::vector<std::string> componentNames() const override;
  Vector value(const Vector& s) const override;
  void setReference(const Vector& s0) override;
  Matrix jacobian(const Vector& s) const override;
  Vector target() const override;
  Vector weights() const override { return weights_; }
  bool targetMarkerPositions(Vector& positions, std::vector<bool>& used) const override;

  /// Pipeline-marker positions used, in component order (valid after configure()).
  const std::vector<int>& markers() const { return markers_; }

 private:
  void requireConfigured() const;

  Value params_;
  std::string name_;
  std::vector<TargetRow> file_rows_;  // from target_file, if given
  int dimension_ = 0, marker_count_ = 0;
  std::vector<int> markers_;
  Vector weights_;
  Vector file_targets_;  // target_file resolved to the order of markers_ (configure())
  Vector reference_;     // s0 of setReference() (d*e, m); empty before
};

}  // namespace softafford::multi_point
