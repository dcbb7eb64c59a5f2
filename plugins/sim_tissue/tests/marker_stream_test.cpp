// MarkerStream: repeatable noise, its standard deviation, dropouts, latency and frame rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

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

// Statistics of noise samples (rows: frames, columns: coordinates, m) against the model
// "independent N(0, sigma^2) on every coordinate of every frame".
struct NoiseStatistics {
  double sigma_x = 0.0, sigma_y = 0.0;  // standard deviation per axis, m
  double max_abs_mean = 0.0;            // largest |mean| of one coordinate, m
  double max_cross_correlation = 0.0;   // largest |r| between two coordinates, same frame
  double max_lag_correlation = 0.0;     // largest |r| of a coordinate with the next frame's
  double ks_distance = 0.0;             // sup |F_n(x / sigma) - Phi(x / sigma)|, all samples
};

double correlation(const Vector& a, const Vector& b) {
  const Vector da = a.array() - a.mean(), db = b.array() - b.mean();
  return da.dot(db) / std::sqrt(da.squaredNorm() * db.squaredNorm());
}

NoiseStatistics noiseStatistics(const Matrix& noise, double sigma) {
  NoiseStatistics r;
  const Index frames = noise.rows(), coordinates = noise.cols();
  double sum_sq[kDim] = {0.0, 0.0};
  for (Index c = 0; c < coordinates; ++c) {
    sum_sq[c % kDim] += noise.col(c).squaredNorm();
    r.max_abs_mean = std::max(r.max_abs_mean, std::abs(noise.col(c).mean()));
    for (Index other = c + 1; other < coordinates; ++other)
      r.max_cross_correlation =
          std::max(r.max_cross_correlation, std::abs(correlation(noise.col(c), noise.col(other))));
    r.max_lag_correlation = std::max(
        r.max_lag_correlation,
        std::abs(correlation(noise.col(c).head(frames - 1), noise.col(c).tail(frames - 1))));
  }
  const double per_axis = static_cast<double>(frames * coordinates / kDim);
  r.sigma_x = std::sqrt(sum_sq[0] / per_axis);
  r.sigma_y = std::sqrt(sum_sq[1] / per_axis);
  std::vector<double> z(noise.data(), noise.data() + noise.size());
  for (double& x : z) x /= sigma;
  std::sort(z.begin(), z.end());
  const double n = static_cast<double>(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double phi = 0.5 * std::erfc(-z[i] / std::sqrt(2.0));
    r.ks_distance = std::max({r.ks_distance, std::abs((i + 1) / n - phi), std::abs(i / n - phi)});
  }
  return r;
}

// Bounds for 2001 frames x 3 markers x 2 axes, each 3-4 standard errors of its statistic
// under the model: sigma per axis (6003 samples, standard error 0.9 %) within 3 %; means
// within 4 sigma / sqrt(2001); correlations (standard error 1 / sqrt(2001) = 0.022) below
// 0.09; the Kolmogorov-Smirnov distance of the 12006 samples below 0.018 (p = 0.001).
// Measured (seed 7): sigma x 1.006, y 0.988; max |mean| 1.4 sigma / sqrt(N); max |r| 0.041
// across coordinates, 0.040 frame to frame; KS distance 0.011.
void expectIndependentGaussian(const NoiseStatistics& r, double sigma, int frames) {
  EXPECT_NEAR(r.sigma_x, sigma, 0.03 * sigma);
  EXPECT_NEAR(r.sigma_y, sigma, 0.03 * sigma);
  EXPECT_LT(r.max_abs_mean, 4.0 * sigma / std::sqrt(frames));
  EXPECT_LT(r.max_cross_correlation, 0.09);
  EXPECT_LT(r.max_lag_correlation, 0.09);
  EXPECT_LT(r.ks_distance, 0.018);
}

TEST(MarkerStream, NoiseStandardDeviationMatchesSigma) {
  MarkerStreamOptions options;
  options.sigma = 2e-4;
  const int frames = 2000;
  const MarkerStream stream = restStream(options, 7, frames);
  const Vector rest = restMarkers();
  Matrix noise(frames + 1, rest.size());
  for (int k = 0; k <= frames; ++k) {
    const auto frame = stream.latest(k * 0.01);
    ASSERT_TRUE(frame);
    noise.row(k) = (frame->positions - rest).transpose();
  }
  const NoiseStatistics r = noiseStatistics(noise, options.sigma);
  std::printf(
      "sigma x %.4f, y %.4f (of sigma); max |mean| %.3f sigma/sqrt(N); max |r| across "
      "coordinates %.4f, frame to frame %.4f; KS distance %.4f\n",
      r.sigma_x / options.sigma, r.sigma_y / options.sigma,
      r.max_abs_mean / (options.sigma / std::sqrt(frames + 1.0)), r.max_cross_correlation,
      r.max_lag_correlation, r.ks_distance);
  expectIndependentGaussian(r, options.sigma, frames + 1);

  // Negative controls: the same checks must reject noise that has the right sigma but is
  // not independent (a per-frame offset shared by all coordinates, 20 % of the variance:
  // measured max |r| 0.243) and noise that is independent but not Gaussian (uniform of the
  // same sigma: measured KS distance 0.060).
  std::mt19937_64 generator(11);
  std::normal_distribution<double> normal(0.0, options.sigma);
  std::uniform_real_distribution<double> uniform(-std::sqrt(3.0) * options.sigma,
                                                 std::sqrt(3.0) * options.sigma);
  Matrix shared(noise.rows(), noise.cols()), flat(noise.rows(), noise.cols());
  for (Index k = 0; k < noise.rows(); ++k) {
    const double offset = normal(generator);
    for (Index c = 0; c < noise.cols(); ++c) {
      shared(k, c) = std::sqrt(0.8) * noise(k, c) + std::sqrt(0.2) * offset;
      flat(k, c) = uniform(generator);
    }
  }
  const NoiseStatistics with_offset = noiseStatistics(shared, options.sigma);
  EXPECT_NEAR(with_offset.sigma_x, options.sigma, 0.03 * options.sigma);
  EXPECT_GT(with_offset.max_cross_correlation, 0.09);
  const NoiseStatistics uniform_noise = noiseStatistics(flat, options.sigma);
  std::printf("negative controls: shared offset max |r| %.4f, uniform KS distance %.4f\n",
              with_offset.max_cross_correlation, uniform_noise.ks_distance);
  EXPECT_NEAR(uniform_noise.sigma_x, options.sigma, 0.03 * options.sigma);
  EXPECT_GT(uniform_noise.ks_distance, 0.018);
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
