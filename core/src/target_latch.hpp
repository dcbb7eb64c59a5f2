// When the run's targets are latched: at the first step (target_frames 1), or once the
// mean of the first target_frames new frames with every marker valid is known.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "target_average.hpp"

namespace softafford::core {

class TargetLatch {
 public:
  explicit TargetLatch(int target_frames) : average_(target_frames) {}
  bool latched() const { return latched_; }
  /// Offers this step's reading (`frame` if the sensor gave one, held markers `s` (d*e, m)
  /// and their validity) until the targets are latched. Returns the marker positions to latch
  /// them from: `s` itself with target_frames 1 (frame or not), otherwise the mean of the
  /// frames once target_frames were counted; nullopt while waiting (no action until then).
  std::optional<Vector> offer(const std::optional<MarkerFrame>& frame, const Vector& s,
                              const std::vector<bool>& valid);
  /// Why the run stops when max_steps passes before the targets are latched.
  std::string notLatchedFault() const;

 private:
  TargetAverage average_;
  bool latched_ = false;
};

}  // namespace softafford::core
