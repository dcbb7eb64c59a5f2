// ActionSet::contains() and the exact support function of action sets: closed forms for the
// ball, the half-ball and the inward radius, and brute-force maxima over grid points that
// contains() accepts (an independent check of the active-set enumeration).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "action_set_support.hpp"
#include "half_ball.hpp"

namespace softafford::minkowski {
namespace {

TEST(ActionSetContains, BallHalfSpacesOffsetsAndInwardBall) {
  ActionSet set = halfBall(1.0, Vector2(1.0, 0.0));  // allowed: x <= 0, |u| <= 1
  EXPECT_TRUE(set.contains(Vector2(-0.5, 0.5)));
  EXPECT_TRUE(set.contains(Vector2(0.0, 1.0)));       // on both boundaries
  EXPECT_FALSE(set.contains(Vector2(0.1, 0.0)));      // wrong side
  EXPECT_FALSE(set.contains(Vector2(-0.8, 0.7)));     // outside the ball (|u| = 1.063)
  EXPECT_TRUE(set.contains(Vector2(0.1, 0.0), 0.1));  // within the tolerance
  set.halfspace_offsets = {0.2};                      // x <= 0.2
  EXPECT_TRUE(set.contains(Vector2(0.15, 0.0)));
  EXPECT_FALSE(set.contains(Vector2(0.25, 0.0)));
  set.halfspace_normals = {Vector2(2.0, 0.0)};  // |n| = 2: b = 0.2 means 2x <= 0.2, x <= 0.1
  EXPECT_FALSE(set.contains(Vector2(0.15, 0.0)));
  set.halfspace_offsets.clear();
  set.inward_radius = 0.3;  // the inward ball pokes through the half-plane
  EXPECT_TRUE(set.contains(Vector2(0.25, 0.0)));
  EXPECT_FALSE(set.contains(Vector2(0.35, 0.0)));
  ActionSet ball;  // no half-spaces: the ball of max(radius, inward)
  ball.radius = 0.5;
  EXPECT_TRUE(ball.contains(Vector3(0.2, 0.2, 0.2)));
  EXPECT_FALSE(ball.contains(Vector3(0.3, 0.3, 0.3)));  // |u| = 0.5196
  EXPECT_TRUE(ball.contains(Vector3(0.3, 0.3, 0.3), 0.02));
}

TEST(ActionSetSupport, BallIsRadiusTimesNorm) {
  ActionSet ball;
  ball.radius = 0.002;
  const Vector c = Vector3(1.0, -2.0, 2.0);  // |c| = 3
  const SupportPoint s = supportPoint(ball, c);
  EXPECT_NEAR(s.value, 0.006, 1e-18);
  EXPECT_NEAR((s.point - 0.002 / 3.0 * c).norm(), 0.0, 1e-18);
  EXPECT_EQ(supportValue(ball, Vector::Zero(3)), 0.0);
}

TEST(ActionSetSupport, HalfDiskClosedForm) {
  // Allowed x <= 0 (normal (1, 0) into the tissue). c . n <= 0: r|c|; else r |c_y| at the
  // corner (0, +-r).
  const double r = 0.5;
  const ActionSet set = halfBall(r, Vector2(1.0, 0.0));
  for (double angle = 0.0; angle < 2.0 * std::numbers::pi; angle += 0.1) {
    const Vector c = Vector2(std::cos(angle), std::sin(angle)) * 3.0;
    const double expected = c(0) <= 0.0 ? r * c.norm() : r * std::abs(c(1));
    const SupportPoint s = supportPoint(set, c);
    EXPECT_NEAR(s.value, expected, 1e-14) << angle;
    EXPECT_TRUE(set.contains(s.point, 1e-12));
    EXPECT_NEAR(c.dot(s.point), s.value, 1e-14);
  }
  EXPECT_NEAR(supportValue(set, Vector2(1.0, 0.0)), 0.0, 1e-15);  // the flat side
}

TEST(ActionSetSupport, InwardRadiusWinsStraightIntoTheTissue) {
  const ActionSet set = halfBall(0.5, Vector2(0.0, -1.0), 0.1);    // allowed y >= 0, push 0.1
  EXPECT_NEAR(supportValue(set, Vector2(0.0, -2.0)), 0.2, 1e-15);  // inward ball: 0.1 * 2
  // Slightly tilted: half-disk corner gives 0.5 |c_x| = 0.05, the inward ball 0.1 |c| = 0.2.
  EXPECT_NEAR(supportValue(set, Vector2(0.1, -2.0)), 0.1 * std::hypot(0.1, 2.0), 1e-15);
  EXPECT_NEAR(supportValue(set, Vector2(1.0, -0.1)), 0.5, 1e-15);  // corner (0.5, 0)
}

/// Brute force: the largest c . u over a grid of spacing h on [-R, R]^d (R the larger
/// radius) of points that contains() accepts. It never exceeds the support value, and comes
/// within sqrt(d) h |c| of it (the maximiser's grid cell has a corner in the convex set...
/// up to the cell's diameter).
void expectMatchesGrid(const ActionSet& set, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const double R = std::max(set.radius, set.inward_radius);
  const int n = d == 2 ? 1000 : 100;
  const double h = 2.0 * R / n;
  for (int trial = 0; trial < (d == 2 ? 12 : 6); ++trial) {
    Vector c(d);
    for (int k = 0; k < d; ++k) c(k) = normal(rng);
    const SupportPoint exact = supportPoint(set, c);
    ASSERT_TRUE(set.contains(exact.point, 1e-12));
    double grid = 0.0;
    Vector u(d);
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b)
        for (int e = 0; e <= (d == 3 ? n : 0); ++e) {
          u(0) = -R + a * h, u(1) = -R + b * h;
          if (d == 3) u(2) = -R + e * h;
          if (set.contains(u)) grid = std::max(grid, c.dot(u));
        }
    EXPECT_LE(grid, exact.value + 1e-15);
    EXPECT_GT(grid, exact.value - std::sqrt(double(d)) * h * c.norm()) << trial;
  }
}

TEST(ActionSetSupport, WedgeWithOffsetsMatchesGrid2D) {
  ActionSet set;
  set.radius = 1.0;
  set.halfspace_normals = {Vector2(1.0, 0.2), Vector2(-0.3, 1.0)};
  set.halfspace_offsets = {0.3, 0.0};
  expectMatchesGrid(set, 2, 7);
  set.inward_radius = 0.4;
  expectMatchesGrid(set, 2, 8);
}

TEST(ActionSetSupport, ThreeHalfSpacesMatchGrid3D) {
  ActionSet set;
  set.radius = 1.0;
  set.halfspace_normals = {Vector3(1.0, 0.0, 0.0), Vector3(0.0, 1.0, 0.3), Vector3(0.2, -0.4, 1.0)};
  set.halfspace_offsets = {0.2, 0.5, 0.0};
  expectMatchesGrid(set, 3, 9);
  set.inward_radius = 0.3;
  expectMatchesGrid(set, 3, 10);
}

TEST(ActionSetSupport, HalfBall3DClosedForm) {
  const double r = 2.0;
  const ActionSet set = halfBall(r, Vector3(0.0, 0.0, 1.0));  // allowed z <= 0
  const Vector up = Vector3(3.0, 4.0, 10.0);                  // rim point: r * |(3, 4)|
  EXPECT_NEAR(supportValue(set, up), 10.0, 1e-13);
  EXPECT_NEAR(supportValue(set, Vector3(3.0, 4.0, -12.0)), r * 13.0, 1e-13);
}

TEST(ActionSetSupport, MismatchedNormalThrows) {
  const ActionSet set = halfBall(1.0, Vector3(0.0, 0.0, 1.0));
  EXPECT_THROW(supportPoint(set, Vector2(1.0, 0.0)), std::invalid_argument);
}

TEST(ActionSetSupport, GapBoundOfTheRegularPolygon) {
  // Disk radius r, K directions: the support points are the regular K-gon; its true gap is
  // r (1 - cos(pi/K)); the bound (L/2) tan(pi/K) = r sin(pi/K) tan(pi/K) is about twice it.
  ActionSet disk;
  disk.radius = 0.3;
  for (int K : {8, 32}) {
    const auto points = supportPoints(disk, sampleDirections(2, K));
    const double gap = 0.3 * (1.0 - std::cos(std::numbers::pi / K));
    const double bound = supportGapBound2(points);
    EXPECT_NEAR(bound, 0.3 * std::sin(std::numbers::pi / K) * std::tan(std::numbers::pi / K),
                1e-15);
    EXPECT_GE(bound, gap);
    EXPECT_LT(bound, 2.1 * gap);
  }
}

}  // namespace
}  // namespace softafford::minkowski
