#include "target_latch.hpp"

namespace softafford::core {

std::optional<Vector> TargetLatch::offer(const std::optional<MarkerFrame>& frame, const Vector& s,
                                         const std::vector<bool>& valid) {
  if (average_.frames() > 1) {
    if (!(frame && average_.add(*frame, s, valid))) return std::nullopt;
    latched_ = true;
    return average_.mean();
  }
  latched_ = true;
  return s;
}

std::string TargetLatch::notLatchedFault() const {
  return "targets not latched: " + std::to_string(average_.count()) + " of " +
         std::to_string(average_.frames()) +
         " target_frames with every marker valid within max_steps";
}

}  // namespace softafford::core
