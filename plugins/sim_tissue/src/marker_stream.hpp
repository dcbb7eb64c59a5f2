// A simulated motion-capture stream: true marker positions in, noisy, late, lossy frames out.
//
// Frames are captured at `rate` Hz: frame k is delivered at run time k / rate. With a latency
// of L frames, frame k carries the tissue state of capture time (k - L) / rate (the rest state
// for capture times before the start), plus Gaussian noise of standard deviation `sigma` (m)
// on every coordinate; each marker independently drops out of a frame with probability
// `dropout` (valid = false, coordinates NaN). The randomness of frame k is drawn from a
// std::mt19937_64 seeded with (seed, k), so a frame is the same whenever and however often it
// is asked for, and a run with the same seed repeats exactly.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "softafford/sensor_source.hpp"
#include "softafford/types.hpp"

namespace softafford::sim_tissue {

struct MarkerStreamOptions {
  double sigma = 0.0;      ///< m, noise standard deviation per coordinate
  double dropout = 0.0;    ///< probability in [0, 1) that a marker is missing from a frame
  int latency_frames = 0;  ///< L >= 0
  double rate = 100.0;     ///< Hz, > 0
};

class MarkerStream {
 public:
  MarkerStream(MarkerStreamOptions options, std::uint64_t seed, int dimension);

  const MarkerStreamOptions& options() const { return options_; }
  /// Forgets the history; the state at time 0 (and before) is `rest_positions` (d*e, m).
  void reset(const Vector& rest_positions);
  /// Records the true positions (d*e, m) at simulation time `t` (s); times must not decrease.
  void record(double t, const Vector& positions);
  /// Frame index delivered at run time `now` (s): floor(now * rate), or nullopt if now < 0.
  std::optional<std::uint64_t> frameIndexAt(double now) const;
  /// The newest frame delivered by run time `now`; nullopt if now < 0 or reset() was never
  /// called. Only the last (L + 2) / rate seconds of records are kept, so `now` should not lag
  /// the newest record by more than that (the run loop reads right after advancing).
  std::optional<MarkerFrame> latest(double now) const;

 private:
  /// True positions at capture time `t`: the last record at or before t (the rest state
  /// before the first record).
  const Vector& trueStateAt(double t) const;

  struct Sample {
    double time;
    Vector positions;
  };
  MarkerStreamOptions options_;
  std::uint64_t seed_;
  int dimension_;
  std::deque<Sample> history_;
};

}  // namespace softafford::sim_tissue
