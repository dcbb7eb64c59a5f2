// HorizonCost and ScaledConstraints: analytic gradients against central finite differences.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "horizon_cost.hpp"
#include "scaled_constraints.hpp"
#include "test_features.hpp"

namespace softafford::mpc {
namespace {

MpcProblem pretensionLike(int horizon, double discount) {
  MpcProblem p;
  p.dimension = 2;
  p.contact_count = 2;
  p.horizon = horizon;
  p.discount = discount;
  p.max_action_norm = 2e-4;
  p.markers.resize(4);
  p.markers << 0.03, 0.08, 0.05, 0.09;
  p.marker_jacobian.resize(4, 4);
  p.marker_jacobian << 0.6, 0.1, 0.2, 0.0,  //
      0.05, 0.5, 0.0, 0.1,                  //
      0.2, 0.0, 0.7, 0.1,                   //
      0.0, 0.1, 0.05, 0.6;
  p.kappa_target.resize(3);
  p.kappa_target << 1.1 * (p.markers.segment(2, 2) - p.markers.head(2)).norm(), 0.0, 0.0;
  p.weights = Vector::Constant(3, 2.0);
  return p;
}

TEST(HorizonCost, GradientMatchesCentralDifferences) {
  MpcProblem p = pretensionLike(4, 0.7);
  Vector dir = p.markers.segment(2, 2) - p.markers.head(2);
  dir.normalize();
  Vector normal(2);
  normal << -dir(1), dir(0);
  const FunctionFeatures f = testing::distanceAndLine(p.markers.head(2), normal);
  p.kappa_target(0) = 1.1 * (p.markers.segment(2, 2) - p.markers.head(2)).norm();
  const HorizonCost cost(p, f);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal01;
  Vector x(p.variableCount());
  for (Index i = 0; i < x.size(); ++i) x(i) = 3e-4 * normal01(rng);
  Vector g;
  cost.evaluate(x, &g);
  const double h = 1e-7;
  double worst = 0.0;
  for (Index i = 0; i < x.size(); ++i) {
    Vector xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    const double fd = (cost.evaluate(xp, nullptr) - cost.evaluate(xm, nullptr)) / (2 * h);
    worst = std::max(worst, std::abs(fd - g(i)));
  }
  // Measured 3.9e-13 against |g| = 8.6e-3 (step 1e-7 m); bound 1e-9 |g|.
  EXPECT_GT(g.norm(), 1e-5);
  EXPECT_LT(worst, 1e-9 * g.norm()) << "worst |fd - analytic| = " << worst;
}

TEST(HorizonCost, CostIsTheDiscountedSumOfPredictedLosses) {
  // Linear features kappa = s: by hand, s_1 = s0 + M a0, s_2 = s_1 + M a1.
  MpcProblem p = pretensionLike(2, 0.5);
  p.kappa_target = p.markers + Vector::Constant(4, 1e-3);
  p.weights = Vector::Ones(4);
  const FunctionFeatures f = testing::linearFeatures(Matrix::Identity(4, 4), Vector::Zero(4));
  Vector x(8);
  x << 1e-4, 0, 0, 1e-4, 2e-4, 0, 0, 0;
  const Vector s1 = p.markers + p.marker_jacobian * x.head(4);
  const Vector s2 = s1 + p.marker_jacobian * x.tail(4);
  const double expected =
      0.5 * (s1 - p.kappa_target).squaredNorm() + 0.5 * 0.5 * (s2 - p.kappa_target).squaredNorm();
  const HorizonCost cost(p, f);
  EXPECT_NEAR(cost.evaluate(x, nullptr), expected, 1e-15 * expected);
  const Matrix s = cost.predictedMarkers(x);
  EXPECT_LT((s.col(1) - s2).norm(), 1e-15);
}

TEST(ScaledConstraints, JacobianMatchesCentralDifferences) {
  MpcProblem p = pretensionLike(3, 0.9);
  p.half_spaces.push_back({0, (Vector(2) << 1.0, 0.0).finished(), 0.0});
  p.half_spaces.push_back({1, (Vector(2) << -2.0, 1.0).finished(), 1e-4});
  LinearStrain strain;
  strain.current = (Vector(3) << 1.39, 1.0, 0.61).finished();
  strain.jacobian.resize(3, 4);
  strain.jacobian << 100, 20, -30, 5,  //
      1, 2, 3, 4,                      //
      -50, 0, 10, 80;
  strain.min = 0.6;
  strain.max = 1.4;
  p.strain = strain;
  const ScaledConstraints c(p, false);
  // 3 steps x (2 norm + 2 half-space rows) + 3 elements x 2 sides x 3 steps.
  ASSERT_EQ(c.count(), 12 + 18);
  const int n = p.variableCount(), m = c.count();
  std::mt19937 rng(3);
  std::normal_distribution<double> normal01;
  Vector u(n);
  for (int i = 0; i < n; ++i) u(i) = 0.5 * normal01(rng);
  std::vector<double> values(m), jac(static_cast<size_t>(m) * n), vp(m), vm(m);
  c.evaluate(u.data(), values.data(), jac.data());
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    Vector up = u, um = u;
    up(i) += 1e-6;
    um(i) -= 1e-6;
    c.evaluate(up.data(), vp.data(), nullptr);
    c.evaluate(um.data(), vm.data(), nullptr);
    for (int r = 0; r < m; ++r)
      worst = std::max(worst, std::abs((vp[r] - vm[r]) / 2e-6 - jac[r * n + i]));
  }
  // Linear rows are exact; the norm rows are quadratic, so central differences are exact up to
  // rounding (values up to ~1e2 / step 1e-6 -> ~1e-8): measured 2.1e-8, bound 1e-7.
  EXPECT_LT(worst, 1e-7);
  // The strain row of element 0, upper side, step 0, by hand: (eps0 + S_0 a - max) / (a_max
  // |S_0|) at a = a_max u_0.
  const Vector a0 = p.max_action_norm * u.head(4);
  const double by_hand = (1.39 + strain.jacobian.row(0).dot(a0) - 1.4) /
                         (p.max_action_norm * strain.jacobian.row(0).norm());
  EXPECT_NEAR(values[12], by_hand, 1e-12);
}

}  // namespace
}  // namespace softafford::mpc
