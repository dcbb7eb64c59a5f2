// The run's targets are latched from the average of the first N new marker frames in which
// every marker is valid (pipeline key `target_frames`, default 1: the first frame, as before).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "softafford/sensor_source.hpp"

namespace softafford::core {

class TargetAverage {
 public:
  explicit TargetAverage(int frames) : frames_(frames) {}
  /// Counts `frame` (positions `s`, d*e) if it is new (its counter differs from the last one
  /// counted) and every marker is valid. Returns true once `frames` frames were counted.
  bool add(const MarkerFrame& frame, const Vector& s, const std::vector<bool>& valid) {
    if (ready()) return true;
    if (last_ && *last_ == frame.frame) return false;
    for (bool v : valid)
      if (!v) return false;
    last_ = frame.frame;
    sum_ = count_ == 0 ? s : Vector(sum_ + s);
    ++count_;
    return ready();
  }
  bool ready() const { return count_ >= frames_; }
  int count() const { return count_; }
  int frames() const { return frames_; }
  Vector mean() const { return sum_ / count_; }

 private:
  int frames_;
  int count_ = 0;
  std::optional<std::uint64_t> last_;
  Vector sum_;
};

}  // namespace softafford::core
