// MarkerStream: repeatable noise, its standard deviation, dropouts, latency and frame rate.
#include <gtest/gtest.h>

#include <cmath>

#include "marker_stream.hpp"

namespace softafford::sim_tissue {
namespace {

constexpr int kDim = 2;

Vector restMarkers() {
  Vector s(kDim * 3);
  s << 0.03, 0.09, 0.05, 0.09, 0.07, 0.09;
  return s;
}

// A stream recorded at 100 Hz for `frames` frames, the true state constant (rest).
MarkerStream restStream(MarkerStreamOptions options, std::uint64_t seed, int frames) {
  MarkerStream stream(options, seed, kDim);
  stream.reset(restMarkers());
  for (int k = 1; k <= frames; ++k) stream.record(k * 0.01, restMarkers());
  return stream;
}

TEST(MarkerStream, SameSeedGivesIdenticalFramesOtherSeedDiffers) {
  MarkerStreamOptions options;
  options.sigma = 1e-4;
  options.dropout = 0.1;
  const MarkerStream a = restStream(options, 42, 50);
  const MarkerStream b = restStream(options, 42, 50);
  const MarkerStream c = restStream(options, 43, 50);
  int differing = 0;
  for (int k = 0; k <= 50; ++k) {
    const auto fa = a.latest(k * 0.01), fb = b.latest(k * 0.01), fc = c.latest(k * 0.01);
    ASSERT_TRUE(fa && fb && fc);
    ASSERT_EQ(fa->valid, fb->valid) << "frame " << k;
    for (Index i = 0; i < fa->positions.size(); ++i) {
      if (std::isnan(fa->positions[i])) {
        EXPECT_TRUE(std::isnan(fb->positions[i]));
      } else {
        EXPECT_EQ(fa->positions[i], fb->positions[i]) << "frame " << k << " entry " << i;
      }
    }
    // The same frame asked for again is the same frame.
    const auto again = a.latest(k * 0.01);
    EXPECT_EQ(again->valid, fa->valid);
    for (Index i = 0; i < fa->positions.size(); ++i) {
      if (fa->valid[i / kDim]) {
        EXPECT_EQ(again->positions[i], fa->positions[i]);
      }
    }
    for (Index i = 0; i < fa->positions.size(); ++i)
      if (fa->valid[i / kDim] && fc->valid[i / kDim] && fa->positions[i] != fc->positions[i])
        ++differing;
  }
  EXPECT_GT(differing, 200);  // of about 51 * 6 * 0.81 = 248 comparable coordinates
}

TEST(MarkerStream, NoiseStandardDeviationMatchesSigma) {
  MarkerStreamOptions options;
  options.sigma = 2e-4;
  const int frames = 2000;
  const MarkerStream stream = restStream(options, 7, frames);
  const Vector rest = restMarkers();
  double sum = 0.0, sum_sq = 0.0;
  int count = 0;
  for (int k = 0; k <= frames; ++k) {
    const auto frame = stream.latest(k * 0.01);
    ASSERT_TRUE(frame);
    for (Index i = 0; i < rest.size(); ++i) {
      const double noise = frame->positions[i] - rest[i];
      sum += noise;
      sum_sq += noise * noise;
      ++count;
    }
  }
  const double mean = sum / count;
  const double stddev = std::sqrt(sum_sq / count - mean * mean);
  EXPECT_NEAR(stddev, options.sigma, 0.1 * options.sigma);
  EXPECT_NEAR(mean, 0.0, 5.0 * options.sigma / std::sqrt(count));
}

TEST(MarkerStream, ZeroSigmaReportsTruePositions) {
  const MarkerStream stream = restStream({}, 1, 5);
  const auto frame = stream.latest(0.03);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->positions, restMarkers());
}

TEST(MarkerStream, DropoutsMarkMarkersInvalidAtTheirProbability) {
  MarkerStreamOptions options;
  options.dropout = 0.2;
  options.sigma = 1e-5;
  const int frames = 3000;
  const MarkerStream stream = restStream(options, 3, frames);
  int dropped = 0, total = 0;
  for (int k = 0; k <= frames; ++k) {
    const auto frame = stream.latest(k * 0.01);
    ASSERT_TRUE(frame);
    ASSERT_EQ(frame->valid.size(), 3u);
    for (int m = 0; m < 3; ++m) {
      ++total;
      const auto xy = frame->positions.segment(kDim * m, kDim);
      if (!frame->valid[m]) {
        ++dropped;
        EXPECT_TRUE(xy.array().isNaN().all()) << "an invalid marker must not carry numbers";
      } else {
        EXPECT_TRUE(xy.allFinite());
      }
    }
  }
  // Binomial standard error sqrt(0.2 * 0.8 / 9003) = 0.0042; 0.02 is about 5 of them.
  EXPECT_NEAR(static_cast<double>(dropped) / total, options.dropout, 0.02);
}

TEST(MarkerStream, LatencyDeliversTheStateOfFrameKMinusL) {
  MarkerStreamOptions options;
  options.latency_frames = 3;
  MarkerStream stream(options, 0, kDim);
  auto state = [](int k) { return Vector::Constant(kDim * 2, 0.001 * k); };
  stream.reset(state(0));
  for (int k = 1; k <= 40; ++k) {
    stream.record(k * 0.01, state(k));
    const auto frame = stream.latest(k * 0.01);
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->frame, static_cast<std::uint64_t>(k));
    const int captured = std::max(k - 3, 0);
    EXPECT_DOUBLE_EQ(frame->positions[0], 0.001 * captured) << "frame " << k;
    EXPECT_NEAR(frame->timestamp, (k - 3) * 0.01, 1e-12);
  }
}

TEST(MarkerStream, SlowerTrackerRepeatsFrames) {
  MarkerStreamOptions options;
  options.rate = 50.0;  // every second control step at 100 Hz
  MarkerStream stream(options, 0, kDim);
  stream.reset(Vector::Zero(kDim));
  // As in the run loop: the world advances one control period, then the frame is read.
  std::vector<std::optional<MarkerFrame>> frames(11);
  for (int k = 1; k <= 10; ++k) {
    stream.record(k * 0.01, Vector::Constant(kDim, k));
    frames[k] = stream.latest(k * 0.01);
    ASSERT_TRUE(frames[k]);
  }
  EXPECT_EQ(frames[3]->frame, 1u);                 // delivered at 0.02 s
  EXPECT_DOUBLE_EQ(frames[3]->positions[0], 2.0);  // state at 0.02 s
  EXPECT_EQ(frames[4]->frame, 2u);
  EXPECT_DOUBLE_EQ(frames[4]->positions[0], 4.0);
  EXPECT_DOUBLE_EQ(frames[9]->positions[0], 8.0);
  EXPECT_FALSE(stream.latest(-1.0).has_value());
}

TEST(MarkerStream, RejectsBadOptions) {
  MarkerStreamOptions bad_rate;
  bad_rate.rate = 0.0;
  EXPECT_THROW(MarkerStream(bad_rate, 0, kDim), std::invalid_argument);
  MarkerStreamOptions bad_dropout;
  bad_dropout.dropout = 1.0;
  EXPECT_THROW(MarkerStream(bad_dropout, 0, kDim), std::invalid_argument);
  MarkerStreamOptions bad_sigma;
  bad_sigma.sigma = std::nan("");
  EXPECT_THROW(MarkerStream(bad_sigma, 0, kDim), std::invalid_argument);
}

}  // namespace
}  // namespace softafford::sim_tissue
