// Per-stage timing statistics of the run loop (ms).
#pragma once

#include <string>
#include <vector>

namespace softafford::core {

struct TimingStats {
  double mean = 0, p50 = 0, p95 = 0, max = 0;
};

/// Collects one duration per stage per step; statistics at the end.
class StageTimings {
 public:
  explicit StageTimings(std::vector<std::string> stages);
  const std::vector<std::string>& stages() const { return stages_; }
  void reserve(int steps);
  void record(int stage, double milliseconds) { samples_[stage].push_back(milliseconds); }
  TimingStats stats(int stage) const;
  /// The latest sample of `stage` (0 if none).
  double last(int stage) const { return samples_[stage].empty() ? 0.0 : samples_[stage].back(); }

 private:
  std::vector<std::string> stages_;
  std::vector<std::vector<double>> samples_;
};

}  // namespace softafford::core
