// The `distance` feature: kappa = |s2 - s1| between two pipeline markers (paper eq. 33),
// optionally with the markers' deviations from the line through their initial positions.
//
// Components (o = 1, or with `line_deviation` 1 + 2 (d - 1)):
//   0          "distance"   |s2 - s1|, m; target: `target` (m) or target_factor * |s2 - s1|(0)
//   2D: 1, 2   "dev<i>"     signed distance of marker i to the initial line, m (normal n =
//                           the line direction rotated by +90 degrees); target 0
//   3D: 1..4   "dev<i>_u", "dev<i>_v"   the offset of marker i from the initial line, in an
//                           orthonormal basis (u, v) of the plane normal to the line; target 0
//
// Why two components per marker in 3D: the Euclidean distance to a line, ||P (s - p0)||, has
// no derivative where it is 0, which is exactly the target. Its two coordinates in the normal
// plane are linear in s (smooth everywhere) and their squares sum to the squared distance, so
// with weight w the loss w/2 (u^2 + v^2) equals w/2 dist^2 -- the term of eq. 33 -- without the
// kink. In 2D the signed distance is linear too. The line (origin: marker 1 at s0, direction
// s2(0) - s1(0)) is derived by setReference(s0); value() and jacobian() with line_deviation
// need it.
//
// Weights: `weights` with one entry applies to the distance; the deviations get
// `line_weight`. With o entries, `weights` gives every component. The paper's loss
// (kappa - kappa*)^2 + sum w_j d_j^2 is 1/2 (kappa - kappa*)^T Q (kappa - kappa*) with
// Q = 2 diag(1, w, w): only the ratio of weights matters for the optimum.
//
// Degenerate input: coincident markers (|s2 - s1| < 1e-12 m) make jacobian() throw
// RuntimeFault; coincident reference markers make target() (no meaningful factor) and, with
// line_deviation, value() and jacobian() (no line) throw RuntimeFault.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "softafford/feature_descriptor.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"

namespace softafford::distance {

/// Parameters: markers, weights, target, target_factor, line_deviation, line_weight.
std::shared_ptr<const ParameterSchema> distanceSchema();

class DistanceFeature : public FeatureDescriptor {
 public:
  /// `params` validated against distanceSchema(). Throws ConfigError for target together
  /// with a target_factor other than 1.
  DistanceFeature(const Value& params, const PluginContext& context);

  void configure(int dimension, int marker_count) override;
  int size() const override { return 1 + (line_deviation_ ? 2 * (dimension_ - 1) : 0); }
  std::vector<std::string> componentNames() const override;
  Vector value(const Vector& s) const override;
  void setReference(const Vector& s0) override;
  Matrix jacobian(const Vector& s) const override;
  Vector target() const override;
  Vector weights() const override { return weights_; }

 private:
  void requireConfigured() const;
  /// Throws RuntimeFault without a reference, or when its markers coincide.
  void requireReference(const char* what) const;

  Value params_;
  std::string name_;
  bool line_deviation_ = false;
  int dimension_ = 0, marker_count_ = 0;
  int first_ = 0, second_ = 1;  // pipeline-marker positions of s1 and s2
  Vector weights_;
  // From setReference(s0): the initial distance |s2 - s1|(0) (m; negative: no reference yet)
  // and, with line_deviation and distinct markers, the initial line: origin (d) and a basis
  // of its normal space (d x (d - 1), orthonormal columns).
  double initial_distance_ = -1.0;
  Vector line_origin_;
  Matrix line_normals_;
};

}  // namespace softafford::distance
