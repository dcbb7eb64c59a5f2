#include "marker_stream.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace softafford::sim_tissue {
namespace {

// Tolerance on times (s): run times are sums of control periods and carry rounding errors.
constexpr double kTimeTolerance = 1e-9;
// Distinguishes this stream's random numbers from other users of the same pipeline seed.
constexpr std::uint32_t kStreamSalt = 0x6d61726bU;  // "mark"

std::mt19937_64 frameGenerator(std::uint64_t seed, std::uint64_t frame) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(frame), static_cast<std::uint32_t>(frame >> 32),
                         kStreamSalt};
  return std::mt19937_64(sequence);
}

}  // namespace

MarkerStream::MarkerStream(MarkerStreamOptions options, std::uint64_t seed, int dimension)
    : options_(options), seed_(seed), dimension_(dimension) {
  if (!(options_.rate > 0.0) || !std::isfinite(options_.rate))
    throw std::invalid_argument("marker rate must be a positive number of Hz");
  if (!(options_.sigma >= 0.0) || !std::isfinite(options_.sigma))
    throw std::invalid_argument("marker noise sigma must be >= 0");
  if (!(options_.dropout >= 0.0 && options_.dropout < 1.0))
    throw std::invalid_argument("marker dropout probability must be in [0, 1)");
  if (options_.latency_frames < 0) throw std::invalid_argument("marker latency must be >= 0");
}

void MarkerStream::reset(const Vector& rest_positions) {
  history_.clear();
  history_.push_back({0.0, rest_positions});
}

void MarkerStream::record(double t, const Vector& positions) {
  if (history_.empty()) {
    history_.push_back({t, positions});
    return;
  }
  if (t < history_.back().time - kTimeTolerance)
    throw std::invalid_argument("marker states must be recorded in time order");
  history_.push_back({t, positions});
  // Keep what the oldest frame that can still be delivered needs: capture times down to
  // t - (L + 2) / rate, and one sample at or before that.
  const double horizon = (options_.latency_frames + 2) / options_.rate;
  while (history_.size() >= 2 && history_[1].time <= t - horizon) history_.pop_front();
}

std::optional<std::uint64_t> MarkerStream::frameIndexAt(double now) const {
  if (!(now >= -kTimeTolerance) || !std::isfinite(now)) return std::nullopt;
  const double k = std::floor(std::max(now, 0.0) * options_.rate + 1e-6);
  return static_cast<std::uint64_t>(k);
}

const Vector& MarkerStream::trueStateAt(double t) const {
  const Sample* best = &history_.front();
  for (const Sample& sample : history_) {
    if (sample.time > t + kTimeTolerance) break;
    best = &sample;
  }
  return best->positions;
}

std::optional<MarkerFrame> MarkerStream::latest(double now) const {
  const std::optional<std::uint64_t> index = frameIndexAt(now);
  if (!index || history_.empty()) return std::nullopt;
  const std::uint64_t k = *index;
  const double capture_time =
      (static_cast<double>(k) - static_cast<double>(options_.latency_frames)) / options_.rate;

  MarkerFrame frame;
  frame.frame = k;
  frame.timestamp = capture_time;
  frame.positions = trueStateAt(capture_time);
  const int markers = dimension_ > 0 ? static_cast<int>(frame.positions.size()) / dimension_ : 0;
  frame.valid.assign(markers, true);

  std::mt19937_64 generator = frameGenerator(seed_, k);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int m = 0; m < markers; ++m) {
    // Always draw the same numbers per marker, so a dropout does not shift later markers.
    const bool dropped = uniform(generator) < options_.dropout;
    for (int k_axis = 0; k_axis < dimension_; ++k_axis) {
      const double noise = options_.sigma * normal(generator);
      double& coordinate = frame.positions[dimension_ * m + k_axis];
      coordinate = dropped ? std::numeric_limits<double>::quiet_NaN() : coordinate + noise;
    }
    frame.valid[m] = !dropped;
  }
  return frame;
}

}  // namespace softafford::sim_tissue
