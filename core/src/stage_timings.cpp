#include "stage_timings.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace softafford::core {

StageTimings::StageTimings(std::vector<std::string> stages)
    : stages_(std::move(stages)), samples_(stages_.size()) {}

void StageTimings::reserve(int steps) {
  // Up to 10^5 steps: max_steps is an upper bound, and 2e9 of it must not allocate 128 GB.
  const int reserved = std::clamp(steps, 0, 100000);
  for (auto& s : samples_) s.reserve(static_cast<std::size_t>(reserved));
}

TimingStats StageTimings::stats(int stage) const {
  std::vector<double> v = samples_[stage];
  TimingStats out;
  if (v.empty()) return out;
  std::sort(v.begin(), v.end());
  auto quantile = [&v](double q) {
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  out.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  out.p50 = quantile(0.5);
  out.p95 = quantile(0.95);
  out.max = v.back();
  return out;
}

}  // namespace softafford::core
