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

TEST(BroydenEstimator, GoodBroydenUpdateReproducesTheLastMotion) {
  BroydenSettings s;
  s.normalized = true;
  s.gain = 1.0;
  BroydenEstimator est(s);
  est.reset(4, 4);
  Probe p;
  const Vector a = p.action(2e-4);
  ASSERT_TRUE(est.update(p.J_true * a, a));
  EXPECT_LT((est.jacobian() * a - p.J_true * a).norm(), 1e-15);
}

TEST(BroydenEstimator, NormalizedUpdateConvergesToTheTrueJacobian) {
  // E <- E (I - a a^T / |a|^2): each probe removes E's component along a; for random probes
  // in R^4, E|E|^2 shrinks by 3/4 per update: after 150, by about (3/4)^75 = 4e-10 in norm.
  BroydenSettings s;
  s.normalized = true;
  s.gain = 1.0;
  BroydenEstimator est(s);
  est.reset(4, 4);
  Probe p;
  const double e0 = (est.jacobian() - p.J_true).norm();
  const double prediction0 = p.predictionError(est.jacobian());
  for (int k = 0; k < 150; ++k) {
    const Vector a = p.action(2e-4);
    est.update(p.J_true * a, a);
  }
  const double ratio = (est.jacobian() - p.J_true).norm() / e0;
  // Measured ratio 2.6e-10 (E's norm); bound 1e-8. Prediction error 1.1 -> 6e-11.
  EXPECT_LT(ratio, 1e-8);
  EXPECT_GT(prediction0, 0.5);
  EXPECT_LT(p.predictionError(est.jacobian()), 1e-8);
}

TEST(BroydenEstimator, AuthorsRawUpdateContractsAtItsExpectedRate) {
  // Raw update, k = 1e5 /m^2, probes with i.i.d. N(0, sigma^2) entries, sigma = 2e-4 m:
  // E[E E^T] contracts by about (1 - 2 k sigma^2) per update, so after N updates
  // |E| / |E0| ~ exp(-N k sigma^2) = exp(-8) = 3.4e-4 for N = 2000 (k sigma^2 = 4e-3).
  BroydenEstimator est;  // the authors' defaults: raw, k = 1e5, J0 = ones
  est.reset(4, 4);
  EXPECT_EQ(est.jacobian(), Matrix::Ones(4, 4));
  Probe p;
  const double e0 = (est.jacobian() - p.J_true).norm();
  const double prediction0 = p.predictionError(est.jacobian());
  for (int k = 0; k < 2000; ++k) {
    const Vector a = p.action(2e-4);
    est.update(p.J_true * a, a);
  }
  const double ratio = (est.jacobian() - p.J_true).norm() / e0;
  // Measured log(ratio) = -8.0 (ratio 3.3e-4); bound: within 0.5 of the expected -8.
  EXPECT_NEAR(std::log(ratio), -8.0, 0.5) << "ratio " << ratio;
  EXPECT_LT(p.predictionError(est.jacobian()), 1e-3 * prediction0);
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
