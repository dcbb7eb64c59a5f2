// backtrackingLineSearch on functions with known minima, with negative controls: an ascent
// direction is never accepted, and steepest descent without the search diverges where with
// it it converges.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>

#include "softafford/line_search.hpp"

namespace softafford {
namespace {

// phi(alpha) = (10 alpha - 3)^2: f along x = 10 alpha of f(x) = (x - 3)^2 from x = 0, with
// phi(0) = 9, phi'(0) = -60 and the minimum at alpha = 0.3. The Armijo condition
// phi <= 9 - 6e-3 alpha fails at alpha = 1 (49) and holds at alpha = 0.5 (4).
double phi(double alpha) {
  return (10.0 * alpha - 3.0) * (10.0 * alpha - 3.0);
}

TEST(LineSearch, BacktracksToTheFirstSufficientDecrease) {
  const LineSearchResult r = backtrackingLineSearch(9.0, -60.0, [](double a) { return phi(a); });
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.step, 0.5);
  EXPECT_EQ(r.value, 4.0);
  EXPECT_EQ(r.trials, 2);
  // A full step that decreases enough is taken at once: phi(1) = 0 for the exact direction.
  const LineSearchResult exact = backtrackingLineSearch(
      9.0, -18.0, [](double a) { return (3.0 * a - 3.0) * (3.0 * a - 3.0); });
  EXPECT_TRUE(exact.accepted);
  EXPECT_EQ(exact.step, 1.0);
  EXPECT_EQ(exact.value, 0.0);
}

TEST(LineSearch, InadmissibleTrialsAreSkipped) {
  const LineSearchResult r = backtrackingLineSearch(
      9.0, -60.0, [](double a) { return a > 0.3 ? std::nullopt : std::optional<double>(phi(a)); });
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.step, 0.25);  // 1 and 0.5 inadmissible
  EXPECT_EQ(r.value, 0.25);
  EXPECT_EQ(r.trials, 3);
}

TEST(LineSearch, AnAscentDirectionIsNeverAccepted) {
  // Negative control: x = -10 alpha climbs (x - 3)^2; no step decreases it.
  int calls = 0;
  const LineSearchResult r = backtrackingLineSearch(9.0, 60.0, [&](double a) {
    ++calls;
    return (-10.0 * a - 3.0) * (-10.0 * a - 3.0);
  });
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.trials, 40);
  EXPECT_EQ(calls, 40);
  EXPECT_EQ(r.step, std::ldexp(1.0, -39));
}

TEST(LineSearch, TheFallbackJudgesOnlyStepsArmijoRejects) {
  int consulted = 0;
  const LineSearchResult r = backtrackingLineSearch(
      9.0, -60.0, [](double a) { return phi(a); },
      [&](double alpha, double value) {
        ++consulted;
        EXPECT_EQ(alpha, 1.0);
        EXPECT_EQ(value, 49.0);
        return true;  // accepts the full step
      });
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.step, 1.0);
  EXPECT_EQ(consulted, 1);
}

// Steepest descent on f(x) = 1/2 x^T A x - b^T x, A = diag(1, 10), b = (1, 2): the minimum is
// x* = A^-1 b = (1, 0.2) with f* = -1/2 b^T A^-1 b = -0.7.
struct Quadratic {
  Eigen::Vector2d a{1.0, 10.0}, b{1.0, 2.0};
  double f(const Eigen::Vector2d& x) const { return 0.5 * x.dot(a.cwiseProduct(x)) - b.dot(x); }
  Eigen::Vector2d gradient(const Eigen::Vector2d& x) const { return a.cwiseProduct(x) - b; }
};

TEST(LineSearch, SteepestDescentReachesAKnownMinimum) {
  const Quadratic q;
  const Eigen::Vector2d minimum(1.0, 0.2);
  Eigen::Vector2d x = Eigen::Vector2d::Zero(), fixed_step = x;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d p = -q.gradient(x);
    const LineSearchResult r = backtrackingLineSearch(q.f(x), q.gradient(x).dot(p),
                                                      [&](double a) { return q.f(x + a * p); });
    ASSERT_TRUE(r.accepted) << "iteration " << k;
    x += r.step * p;
    fixed_step -= q.gradient(fixed_step);  // negative control: always the full step
  }
  const double error = (x - minimum).norm();
  std::printf(
      "steepest descent with the line search: |x - x*| = %.3e, f - f* = %.3e; "
      "with the full step: |x - x*| = %.3e\n",
      error, q.f(x) + 0.7, (fixed_step - minimum).norm());
  // Measured 3.5e-9: within sqrt(eps) ~ 1e-8 of x*, f is flat to round-off (f - f* ~ 1e-16),
  // so the Armijo test cannot tell points apart any closer.
  EXPECT_LT(error, 1e-8);
  EXPECT_NEAR(q.f(x), -0.7, 1e-15);
  // The full step multiplies the stiff component's error by 1 - 10 = -9 each iteration.
  EXPECT_GT((fixed_step - minimum).norm(), 1e100);
}

}  // namespace
}  // namespace softafford
