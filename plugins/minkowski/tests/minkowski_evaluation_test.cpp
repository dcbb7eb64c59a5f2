// The minkowski metric's numbers against hand-computed cases: Y_ij and the areas / volumes
// of J G (eqs. 22, 23), Minkowski sums (eq. 28), the area metric (eq. 29), and Delta L_m
// (eq. 26) from the aggregated polygons against the exact support-function value, for
// l = 2 and l = 3 contacts, within the computed K-gon discretisation bound.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "action_set_support.hpp"
#include "convex_sets.hpp"
#include "half_ball.hpp"
#include "minkowski_evaluation.hpp"
#include "softafford/config_error.hpp"

namespace softafford::minkowski {
namespace {

constexpr double kPi = std::numbers::pi;

ActionSet disk(double radius) {
  ActionSet set;
  set.radius = radius;
  return set;
}

/// A query on e markers with features kappa = D s (so dkappa/ds = D), Q = weights.
AffordanceQuery query(int d, std::vector<Matrix> jacobians, std::vector<ActionSet> sets,
                      const Matrix& D, const Vector& kappa, const Vector& target,
                      const Vector& weights) {
  AffordanceQuery q;
  q.dimension = d;
  for (std::size_t j = 0; j < jacobians.size(); ++j) q.contact_nodes.push_back(int(j));
  q.marker_jacobians = std::move(jacobians);
  q.action_sets = std::move(sets);
  q.dkappa_ds = D;
  q.kappa = kappa;
  q.kappa_target = target;
  q.weights = weights;
  return q;
}

/// One marker, identity features: Delta L_m direction g = -2 Q (s - s*).
AffordanceQuery singleMarker(int d, std::vector<Matrix> jacobians, std::vector<ActionSet> sets) {
  const Vector kappa = Vector::Zero(d), target = Vector::LinSpaced(d, 1.0, 2.0);
  return query(d, std::move(jacobians), std::move(sets), Matrix::Identity(d, d), kappa, target,
               Vector::Ones(d));
}

double regularPolygonArea(int K, double r) {
  return 0.5 * K * r * r * std::sin(2.0 * kPi / K);
}

Matrix randomMatrix(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  Matrix m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

TEST(MinkowskiEvaluation, DiagonalJacobianOnADisk) {
  // J = diag(2, 3), G = disk r: Y = 6; area of J G = 6 pi r^2, of its K-gon approximation
  // 6 (K/2) r^2 sin(2 pi / K) (relative error 1 - K sin(2pi/K)/(2pi): 0.64 % at K = 32).
  const double r = 0.002;
  Matrix J = Vector2(2.0, 3.0).asDiagonal();
  for (int K : {16, 32, 64}) {
    const auto result = evaluate(singleMarker(2, {J}, {disk(r)}), {K, AffordanceSource::Support});
    EXPECT_NEAR(result.manipulability(0, 0), 6.0, 1e-14);
    EXPECT_NEAR(result.area_metric, 6.0 * regularPolygonArea(K, r), 1e-13 * r * r);
    const double relative = 1.0 - K * std::sin(2.0 * kPi / K) / (2.0 * kPi);
    EXPECT_NEAR(result.area_metric / (6.0 * kPi * r * r), 1.0 - relative, 1e-12);
    // Delta L_m, exact: g = -2 (0 - (1, 2)) = (2, 4); r |J^T g| = r |(4, 12)|.
    EXPECT_NEAR(result.support, r * std::hypot(4.0, 12.0), 1e-16);
  }
}

TEST(MinkowskiEvaluation, AreaIsManipulabilityTimesActionSetArea) {
  // Eq. 23 for random J and a half-disk with an inward radius: A(J P) = Y A(P).
  std::mt19937 rng(3);
  const ActionSet set = halfBall(0.01, Vector2(0.6, 0.8), 0.004);
  const auto base = evaluate(singleMarker(2, {Matrix::Identity(2, 2)}, {set}), {32});
  for (int trial = 0; trial < 10; ++trial) {
    const Matrix J = randomMatrix(rng, 2, 2);
    const auto result = evaluate(singleMarker(2, {J}, {set}), {32});
    EXPECT_NEAR(result.manipulability(0, 0), std::abs(J.determinant()), 1e-12);
    EXPECT_NEAR(result.area_metric, std::abs(J.determinant()) * base.area_metric,
                1e-12 * base.area_metric * result.manipulability(0, 0));
  }
}

TEST(MinkowskiEvaluation, HalfDiskPolygonArea) {
  // Allowed x <= 0: support points at the K/2 - 1 arc directions and the corners (0, +-r),
  // an inscribed polygon of K/2 equal arcs: area (K/4) r^2 sin(2 pi / K) (pi r^2 / 2 - 0.64 %
  // at K = 32). With an inward radius 0.4 r the set grows (the hull takes in the small disk).
  const double r = 0.5;
  const auto half =
      evaluate(singleMarker(2, {Matrix::Identity(2, 2)}, {halfBall(r, Vector2(1.0, 0.0))}), {32});
  EXPECT_NEAR(half.area_metric, 0.25 * 32 * r * r * std::sin(2.0 * kPi / 32), 1e-14);
  const auto pushed = evaluate(
      singleMarker(2, {Matrix::Identity(2, 2)}, {halfBall(r, Vector2(1.0, 0.0), 0.4 * r)}), {32});
  EXPECT_GT(pushed.area_metric, half.area_metric + 0.1 * r * r);
  EXPECT_LT(pushed.area_metric, kPi * r * r);
}

TEST(MinkowskiEvaluation, SumOfScaledDisksIsTheScaledPolygon) {
  // 2 I G (+) 3 I G, G the disk r: the regular K-gon of radius 5 r (same orientation), on
  // both markers; the area metric sums them.
  const double r = 0.001;
  Matrix J1(4, 2), J2(4, 2);
  J1 << 2, 0, 0, 2, 2, 0, 0, 2;
  J2 << 3, 0, 0, 3, 3, 0, 0, 3;
  const auto q = query(2, {J1, J2}, {disk(r), disk(r)}, Matrix::Identity(4, 4), Vector::Zero(4),
                       Vector::Ones(4), Vector::Ones(4));
  const auto result = evaluate(q, {32});
  ASSERT_EQ(result.marker_areas.size(), 2u);
  EXPECT_NEAR(result.marker_areas[0], regularPolygonArea(32, 5.0 * r), 1e-12 * r * r);
  EXPECT_NEAR(result.area_metric, 2.0 * regularPolygonArea(32, 5.0 * r), 1e-12 * r * r);
}

TEST(ConvexSets, MergeAndCgalMinkowskiSumsMatchTheHullOfVertexSums) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<Vector> a, b;
    for (int k = 0; k < 12; ++k) a.push_back(randomMatrix(rng, 2, 1));
    for (int k = 0; k < 9; ++k) b.push_back(randomMatrix(rng, 2, 1));
    const ConvexSet cgal = minkowskiSum(convexHull(a, 2), convexHull(b, 2), PolygonSum::Cgal);
    const ConvexSet merged = minkowskiSum(convexHull(a, 2), convexHull(b, 2), PolygonSum::Merge);
    std::vector<Vector> sums;
    for (const Vector& x : a)
      for (const Vector& y : b) sums.push_back(x + y);
    const ConvexSet reference = convexHull(sums, 2);  // convex_hull_2
    EXPECT_NEAR(cgal.measure, reference.measure, 1e-12 * reference.measure);
    EXPECT_NEAR(merged.measure, reference.measure, 1e-12 * reference.measure);
    EXPECT_EQ(merged.vertices.size(), reference.vertices.size());
    for (const Vector& dir : sampleDirections(2, 16)) {
      EXPECT_NEAR(supportValue(cgal, dir), supportValue(reference, dir), 1e-12);
      EXPECT_NEAR(supportValue(merged, dir), supportValue(reference, dir), 1e-12);
    }
  }
}

/// support - polygon must be in [0, bound] (d = 2); returns (support - polygon) / bound.
double expectPolygonWithinBound(const AffordanceQuery& q, int K) {
  const auto result = evaluate(q, {K}, true);
  const double gap = result.support - result.polygon;
  EXPECT_GE(gap, -1e-12 * result.support);
  EXPECT_LE(gap, result.polygon_gap_bound + 1e-12 * result.support);
  EXPECT_GT(result.support, 0.0);
  return result.polygon_gap_bound > 0.0 ? gap / result.polygon_gap_bound : 0.0;
}

TEST(MinkowskiEvaluation, PolygonAgreesWithSupportWithinTheBound2D) {
  // Random Jacobians of 2 markers, o = 2 and o = 3 features (D random), l = 2 and l = 3
  // contacts with half-disks in various directions, some with an inward radius.
  std::mt19937 rng(11);
  double worst_ratio = 0.0, worst_relative[2] = {0.0, 0.0};
  for (int l : {2, 3}) {
    for (int o : {2, 3}) {
      for (int trial = 0; trial < 10; ++trial) {
        std::vector<Matrix> jacobians;
        std::vector<ActionSet> sets;
        for (int j = 0; j < l; ++j) {
          jacobians.push_back(randomMatrix(rng, 4, 2));
          const Vector normal = randomMatrix(rng, 2, 1);
          sets.push_back(halfBall(0.002, normal, j == 1 ? 0.0005 : 0.0));
        }
        const auto q = query(2, jacobians, sets, randomMatrix(rng, o, 4), randomMatrix(rng, o, 1),
                             randomMatrix(rng, o, 1), Vector::LinSpaced(o, 1.0, 3.0));
        worst_ratio = std::max(worst_ratio, expectPolygonWithinBound(q, 32));
        for (int i = 0; i < 2; ++i) {
          const auto result = evaluate(q, {i == 0 ? 16 : 64}, true);
          worst_relative[i] =
              std::max(worst_relative[i], (result.support - result.polygon) / result.support);
        }
      }
    }
  }
  std::printf("2D: worst gap / bound %.3f; worst relative gap %.3e (K = 16), %.3e (K = 64)\n",
              worst_ratio, worst_relative[0], worst_relative[1]);
  // Measured: the gap reaches 0.046 of the bound (the bound is loose: a regular K-gon's gap
  // is half of it, and most directions see much less); relative gap 1.6e-2 at K = 16,
  // 8.3e-4 at K = 64 (second order in 1/K: 19x smaller for 4x the vertices).
  EXPECT_LT(worst_ratio, 0.1);
  EXPECT_LT(worst_relative[0], 2.5e-2);
  EXPECT_LT(worst_relative[1], 1.2e-3);
  RecordProperty("worst_gap_over_bound", std::to_string(worst_ratio));
}

TEST(MinkowskiEvaluation, CgalAndMergeSumsGiveTheSameNumbers) {
  std::mt19937 rng(14);
  const auto q = query(
      2, {randomMatrix(rng, 4, 2), randomMatrix(rng, 4, 2), randomMatrix(rng, 4, 2)},
      {disk(0.002), halfBall(0.002, Vector2(0.0, 1.0), 0.001), disk(0.001)},
      randomMatrix(rng, 2, 4), randomMatrix(rng, 2, 1), randomMatrix(rng, 2, 1), Vector::Ones(2));
  MinkowskiOptions merge{32}, cgal{32};
  cgal.polygon_sum = PolygonSum::Cgal;
  const auto a = evaluate(q, merge, true), b = evaluate(q, cgal, true);
  EXPECT_NEAR(a.polygon, b.polygon, 1e-12 * a.polygon);
  EXPECT_NEAR(a.area_metric, b.area_metric, 1e-12 * a.area_metric);
}

TEST(MinkowskiEvaluation, OneFeatureComponentUsesIntervals) {
  std::mt19937 rng(12);
  const auto q = query(2, {randomMatrix(rng, 2, 2), randomMatrix(rng, 2, 2)},
                       {halfBall(1.0, Vector2(1.0, 0.0)), disk(0.5)}, randomMatrix(rng, 1, 2),
                       Vector::Constant(1, 0.3), Vector::Constant(1, -0.2), Vector::Ones(1));
  expectPolygonWithinBound(q, 32);
}

TEST(MinkowskiEvaluation, ManyFeaturesProjectPerMarker) {
  // o = 4 > 3: the per-marker projection. With one marker it is the polygon value of
  // Delta L_m exactly (the sum over contacts of h_{P_j}(c_j)), so within the bound.
  std::mt19937 rng(13);
  const auto one_marker =
      query(2, {randomMatrix(rng, 2, 2), randomMatrix(rng, 2, 2), randomMatrix(rng, 2, 2)},
            {disk(0.002), halfBall(0.002, Vector2(0.0, 1.0)), disk(0.001)}, randomMatrix(rng, 4, 2),
            randomMatrix(rng, 4, 1), randomMatrix(rng, 4, 1), Vector::Ones(4));
  expectPolygonWithinBound(one_marker, 32);
  // Two markers: an upper bound (the markers' maxima need not share one action).
  const auto two_markers = query(2, {randomMatrix(rng, 4, 2), randomMatrix(rng, 4, 2)},
                                 {disk(0.002), disk(0.002)}, randomMatrix(rng, 4, 4),
                                 randomMatrix(rng, 4, 1), randomMatrix(rng, 4, 1), Vector::Ones(4));
  const auto result = evaluate(two_markers, {64}, true);
  std::printf("o = 4, two markers: per-marker polygon / support = %.3f\n",
              result.polygon / result.support);
  EXPECT_GT(result.polygon, 1.03 * result.support);  // measured: 1.059 times here
}

TEST(MinkowskiEvaluation, ThreeDimensionalBallAndHalfBall) {
  // J = diag(1, 2, 3) on a ball r: Y = 6, volume of J P = 6 vol(P) (P: the hull of K
  // Fibonacci support points, inscribed in the ball: measured 8.9 % / 2.3 % below 4/3 pi r^3
  // at K = 64 / 256).
  const double r = 0.01;
  const Matrix J = Vector3(1.0, 2.0, 3.0).asDiagonal();
  const auto unit = evaluate(singleMarker(3, {Matrix::Identity(3, 3)}, {disk(r)}), {64});
  const auto mapped = evaluate(singleMarker(3, {J}, {disk(r)}), {64});
  EXPECT_NEAR(mapped.manipulability(0, 0), 6.0, 1e-14);
  EXPECT_NEAR(mapped.area_metric, 6.0 * unit.area_metric, 1e-12 * mapped.area_metric);
  const double ball = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(unit.area_metric / ball, 0.911, 0.002);
  const auto fine = evaluate(singleMarker(3, {Matrix::Identity(3, 3)}, {disk(r)}), {256});
  EXPECT_NEAR(fine.area_metric / ball, 0.977, 0.002);

  // Polygon vs support for l = 2, 3 on random 3D Jacobians and half-balls, o = 3 features:
  // polygon <= support, and the gap shrinks with K (measured relative: 4.1e-2 at K = 32,
  // 1.3e-2 at K = 128: about 1/K, the squared spacing of K points on the sphere).
  std::mt19937 rng(21);
  double worst[2] = {0.0, 0.0};
  for (int l : {2, 3}) {
    for (int trial = 0; trial < (l == 2 ? 5 : 2); ++trial) {
      std::vector<Matrix> jacobians;
      std::vector<ActionSet> sets;
      for (int j = 0; j < l; ++j) {
        jacobians.push_back(randomMatrix(rng, 6, 3));
        sets.push_back(halfBall(0.002, randomMatrix(rng, 3, 1), j == 0 ? 0.0005 : 0.0));
      }
      const auto q = query(3, jacobians, sets, randomMatrix(rng, 3, 6), randomMatrix(rng, 3, 1),
                           randomMatrix(rng, 3, 1), Vector::Ones(3));
      for (int i = 0; i < 2; ++i) {
        const auto result = evaluate(q, {i == 0 ? 32 : 128}, true);
        const double relative = (result.support - result.polygon) / result.support;
        EXPECT_GE(relative, -1e-12);
        worst[i] = std::max(worst[i], relative);
        EXPECT_GT(result.area_metric, 0.0);
      }
    }
  }
  std::printf("3D: worst relative gap %.3e (K = 32), %.3e (K = 128)\n", worst[0], worst[1]);
  EXPECT_LT(worst[0], 5e-2);
  EXPECT_LT(worst[1], 1.6e-2);
}

TEST(MinkowskiEvaluation, RankDeficientJacobianGivesZeroManipulability) {
  Matrix J(2, 2);
  J << 1.0, 2.0, 2.0, 4.0;  // rank 1: J G is a segment
  const auto result =
      evaluate(singleMarker(2, {J, Matrix::Zero(2, 2)}, {disk(0.01), disk(0.01)}), {32}, true);
  EXPECT_EQ(result.manipulability(0, 1), 0.0);
  EXPECT_NEAR(result.manipulability(0, 0), 0.0, 1e-15);
  EXPECT_EQ(result.area_metric, 0.0);
  // g = (2, 4): J^T g = (10, 20), exact support 0.01 * |(10, 20)|; the polygon within bound.
  EXPECT_NEAR(result.support, 0.01 * std::hypot(10.0, 20.0), 1e-15);
  EXPECT_GE(result.support - result.polygon, -1e-15);
  EXPECT_LE(result.support - result.polygon, result.polygon_gap_bound + 1e-15);
  const auto flat3 = evaluate(singleMarker(3, {Matrix::Zero(3, 3)}, {disk(0.01)}), {32}, true);
  EXPECT_EQ(flat3.area_metric, 0.0);
  EXPECT_EQ(flat3.support, 0.0);
}

TEST(MinkowskiEvaluation, MisfitQueriesAreRuntimeFaults) {
  auto q = singleMarker(2, {Matrix::Identity(2, 2)}, {disk(0.01)});
  q.action_sets.clear();
  EXPECT_THROW(evaluate(q, {}), RuntimeFault);
  q = singleMarker(2, {Matrix::Identity(3, 2)}, {disk(0.01)});
  EXPECT_THROW(evaluate(q, {}), RuntimeFault);
  q = singleMarker(2, {Matrix::Identity(2, 2)}, {halfBall(0.01, Vector3(1, 0, 0))});
  EXPECT_THROW(evaluate(q, {}), RuntimeFault);
  q = singleMarker(2, {Matrix::Identity(2, 2)}, {disk(0.01)});
  q.weights = Vector::Ones(3);
  EXPECT_THROW(evaluate(q, {}), RuntimeFault);
}

}  // namespace
}  // namespace softafford::minkowski
