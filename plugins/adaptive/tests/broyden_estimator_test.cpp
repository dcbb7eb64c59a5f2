// BroydenEstimator against a known constant Jacobian probed with random actions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "broyden_estimator.hpp"

namespace softafford::adaptive {
namespace {

struct Probe {
  std::mt19937 rng{21};
  std::normal_distribution<double> n01;
  Matrix J_true;
  Probe() {
    J_true = Matrix::NullaryExpr(4, 4, [&] { return 0.3 * n01(rng); });
    J_true.diagonal().array() += 0.8;
  }
  Vector action(double sigma) {
    return Vector::NullaryExpr(4, [&] { return sigma * n01(rng); });
  }
  // Mean |J a - ds| / |ds| over fresh probes (the one-step prediction error).
  double predictionError(const Matrix& J, int probes = 200) {
    double sum = 0.0;
    for (int i = 0; i < probes; ++i) {
      const Vector a = action(2e-4);
      sum += (J * a - J_true * a).norm() / (J_true * a).norm();
    }
    return sum / probes;
  }
};

// Broyden's good update (normalized, gain 1) from J_hat = ones, 4 x 4.
BroydenEstimator goodBroyden() {
  BroydenSettings s;
  s.normalized = true;
  s.gain = 1.0;
  BroydenEstimator est(s);
  est.reset(4, 4);
  return est;
}

TEST(BroydenEstimator, GoodBroydenUpdateReproducesTheLastMotion) {
  BroydenEstimator est = goodBroyden();
  Probe p;
  const Vector a = p.action(2e-4);
  ASSERT_TRUE(est.update(p.J_true * a, a));
  EXPECT_LT((est.jacobian() * a - p.J_true * a).norm(), 1e-15);
}

// Probes `est` `updates` times with random actions of scale 2e-4 m on the true Jacobian.
struct ProbeOutcome {
  double ratio = 0.0;        // |J_hat - J_true| after / before
  double prediction0 = 0.0;  // mean relative one-step prediction error before
  double prediction = 0.0;   // and after
};

ProbeOutcome probe(BroydenEstimator& est, int updates) {
  Probe p;
  ProbeOutcome out;
  const double e0 = (est.jacobian() - p.J_true).norm();
  out.prediction0 = p.predictionError(est.jacobian());
  for (int k = 0; k < updates; ++k) {
    const Vector a = p.action(2e-4);
    est.update(p.J_true * a, a);
  }
  out.ratio = (est.jacobian() - p.J_true).norm() / e0;
  out.prediction = p.predictionError(est.jacobian());
  return out;
}

TEST(BroydenEstimator, NormalizedUpdateConvergesToTheTrueJacobian) {
  // E <- E (I - a a^T / |a|^2): each probe removes E's component along a; for random probes
  // in R^4, E|E|^2 shrinks by 3/4 per update: after 150, by about (3/4)^75 = 4e-10 in norm.
  BroydenEstimator est = goodBroyden();
  const ProbeOutcome out = probe(est, 150);
  // Measured: ratio 9.4e-14 (rounding has taken over); prediction error 1.9 -> 2.1e-13.
  // Bounds 1e-11.
  EXPECT_LT(out.ratio, 1e-11);
  EXPECT_GT(out.prediction0, 0.5);
  EXPECT_LT(out.prediction, 1e-11);
}

TEST(BroydenEstimator, AuthorsRawUpdateContractsAtItsExpectedRate) {
  // Raw update, k = 1e5 /m^2, probes with i.i.d. N(0, sigma^2) entries, sigma = 2e-4 m:
  // E[E E^T] contracts by about (1 - 2 k sigma^2) per update, so after N updates
  // |E| / |E0| ~ exp(-N k sigma^2) = exp(-8) = 3.4e-4 for N = 2000 (k sigma^2 = 4e-3).
  BroydenEstimator est;  // the authors' defaults: raw, k = 1e5, J0 = ones
  est.reset(4, 4);
  EXPECT_EQ(est.jacobian(), Matrix::Ones(4, 4));
  const ProbeOutcome out = probe(est, 2000);
  // Measured: log(ratio) = -7.81 (ratio 4.0e-4); prediction error 1.9 -> 7.3e-4. Bounds:
  // log(ratio) within 0.5 of the expected -8, prediction error below 1e-3 of the start.
  EXPECT_NEAR(std::log(out.ratio), -8.0, 0.5) << "ratio " << out.ratio;
  EXPECT_LT(out.prediction, 1e-3 * out.prediction0);
}

TEST(BroydenEstimator, TinyActionsAndBadSizes) {
  BroydenEstimator est;
  est.reset(4, 2);
  EXPECT_FALSE(est.update(Vector::Ones(4), Vector::Zero(2)));
  EXPECT_EQ(est.jacobian(), Matrix::Ones(4, 2));
  EXPECT_THROW(est.update(Vector::Ones(3), Vector::Ones(2)), std::invalid_argument);
  EXPECT_THROW(est.update(Vector::Constant(4, NAN), Vector::Ones(2)), std::invalid_argument);
}

}  // namespace
}  // namespace softafford::adaptive
