// The run loop's features stage: the targets latched once, then each step's features, their
// Jacobian and the loss (FeatureStack, paper eqs. 5 and 7).
#pragma once

#include <optional>
#include <vector>

#include "feature_stack.hpp"

namespace softafford::core {

/// The targets, latched from the initial marker positions s0.
struct LatchedTargets {
  Vector kappa;    ///< kappa* (o); empty until latched
  Vector markers;  ///< marker targets (d*e, m): the features' where they define them, else s0
  std::vector<bool> used;    ///< e entries, true for targeted markers (may be empty)
  bool has_markers = false;  ///< some feature defines marker targets (a marker RMSE exists)
  /// RMS distance (m) of `s` (d*e) to the targets of the used markers (every marker when
  /// `used` is shorter); nullopt when no marker is used.
  std::optional<double> markerRmse(const Vector& s, int dimension) const;
};

/// One step's features at the measured markers.
struct FeatureValues {
  Vector kappa;      ///< o
  Matrix dkappa_ds;  ///< o x (d*e)
  double loss = 0.0;
};

class FeatureStage {
 public:
  /// Does not own the features.
  explicit FeatureStage(FeatureStack& features) : features_(features) {}
  /// Latches the targets from `s0` (d*e, m): kappa* first (features latch their references
  /// in it), then the marker targets.
  const LatchedTargets& latch(const Vector& s0);
  /// kappa, dkappa/ds and the loss at `s` (d*e, m) against the latched targets.
  const FeatureValues& evaluate(const Vector& s);
  Vector weights() const { return features_.weights(); }  ///< diagonal of Q (o)
  const LatchedTargets& targets() const { return targets_; }
  /// The last evaluation (empty kappa and loss 0 before the first).
  const FeatureValues& values() const { return values_; }

 private:
  FeatureStack& features_;
  LatchedTargets targets_;
  FeatureValues values_;
};

}  // namespace softafford::core
