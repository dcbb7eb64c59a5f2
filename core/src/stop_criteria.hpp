// The `stop:` criteria of a pipeline: when the task counts as achieved.
#pragma once

#include <optional>
#include <string>

#include "softafford/types.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

/// Any configured criterion that holds on `hold_steps` consecutive checks stops the run:
/// - loss_below: L < bound;
/// - feature_error_below: |kappa_i - kappa*_i| < bound_i for every component (one bound for
///   all, or one per component);
/// - loss_reduction: L < fraction * L(initial).
/// A pipeline without any (checked when it is loaded) is a fixed-duration run
/// (`fixed_duration: true`): it counts as achieved when it reaches max_steps.
class StopCriteria {
 public:
  /// No criterion and not fixed-duration (the run ends at max_steps, not achieved).
  StopCriteria() = default;
  /// Throws ConfigError at `feature_error_below` if its size is neither 1 nor feature_size.
  StopCriteria(const Value& stop_section, int feature_size);
  /// The name of the criterion that is met, or nullopt.
  std::optional<std::string> check(const Vector& kappa, const Vector& target, double loss,
                                   double initial_loss);
  bool fixedDuration() const { return fixed_duration_; }

 private:
  std::optional<double> loss_below_, loss_reduction_;
  std::optional<Vector> feature_error_below_;
  int hold_steps_ = 1;
  bool fixed_duration_ = false;
  int held_ = 0;
};

}  // namespace softafford::core
