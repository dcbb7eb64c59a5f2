// The manipulability sets the minkowski metric reports for figures (minkowski_sets.hpp,
// AffordanceMetric::manipulabilitySets) against independent computations: a mapped K-gon's
// area is |det J_ij| times the K-gon's (regular polygon formula), the Minkowski sum's support
// in every direction is the sum of the single sets' supports (and within the K-gon bound of
// the exact support functions of G_j), its area is at least Brunn-Minkowski's bound, and
// each marker's direction and reach follow from the query by hand.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>

#include "action_set_support.hpp"
#include "half_ball.hpp"
#include "minkowski_metric.hpp"
#include "minkowski_sets.hpp"

namespace softafford::minkowski {
namespace {

constexpr double kPi = std::numbers::pi;

double shoelace(const std::vector<Vector>& polygon) {
  double twice = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vector& a = polygon[k];
    const Vector& b = polygon[(k + 1) % polygon.size()];
    twice += a(0) * b(1) - a(1) * b(0);
  }
  return 0.5 * twice;
}

double maxDot(const std::vector<Vector>& vertices, const Vector& u) {
  double best = -1e300;
  for (const Vector& v : vertices) best = std::max(best, u.dot(v));
  return best;
}

/// Two markers, two contacts: kappa = s (identity features), target s* = s + offsets.
AffordanceQuery twoMarkerQuery(const Matrix& J0, const Matrix& J1, ActionSet a, ActionSet b) {
  AffordanceQuery q;
  q.dimension = 2;
  q.contact_nodes = {10, 20};
  q.marker_jacobians = {J0, J1};
  q.action_sets = {std::move(a), std::move(b)};
  q.dkappa_ds = Matrix::Identity(4, 4);
  q.kappa = Vector::Zero(4);
  q.kappa_target = (Vector(4) << 1.0e-3, -2.0e-3, 0.5e-3, 1.0e-3).finished();
  q.weights = (Vector(4) << 1.0, 2.0, 3.0, 4.0).finished();
  return q;
}

TEST(ManipulabilitySets, AreasAreDeterminantTimesTheKGon) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const double r = 2.0e-4;
  ActionSet disk;
  disk.radius = r;
  for (int K : {8, 32}) {
    Matrix J0(4, 2), J1(4, 2);
    for (Index k = 0; k < 8; ++k) J0.data()[k] = normal(rng), J1.data()[k] = normal(rng);
    const ManipulabilitySets sets =
        manipulabilitySets(twoMarkerQuery(J0, J1, disk, disk), {K, AffordanceSource::Support});
    ASSERT_EQ(sets.markers.size(), 2u);
    ASSERT_EQ(sets.action_sets.size(), 2u);
    // The K-gon inscribed in the disk: (K/2) r^2 sin(2 pi / K).
    const double kgon = 0.5 * K * r * r * std::sin(2.0 * kPi / K);
    EXPECT_NEAR(shoelace(sets.action_sets[0]), kgon, 1e-12 * kgon);
    for (int i = 0; i < 2; ++i) {
      const MarkerManipulabilitySets& m = sets.markers[i];
      ASSERT_EQ(m.contact_sets.size(), 2u);
      for (int j = 0; j < 2; ++j) {
        const Matrix block = (j == 0 ? J0 : J1).middleRows(2 * i, 2);
        const double expected = std::abs(block.determinant()) * kgon;
        EXPECT_NEAR(m.contact_measures[j], expected, 1e-10 * expected) << K << " " << i << j;
        EXPECT_NEAR(shoelace(m.contact_sets[j]), m.contact_measures[j], 1e-10 * expected);
        EXPECT_EQ(m.contact_sets[j].size(), static_cast<std::size_t>(K));
      }
      // Brunn-Minkowski: sqrt(area(A + B)) >= sqrt(area A) + sqrt(area B); two images of
      // one disk under different maps are not homothetic, so strictly.
      const double bound =
          std::pow(std::sqrt(m.contact_measures[0]) + std::sqrt(m.contact_measures[1]), 2);
      EXPECT_GT(m.sum_measure, bound * (1 + 1e-6));
      EXPECT_NEAR(shoelace(m.sum), m.sum_measure, 1e-10 * m.sum_measure);
    }
  }
}

TEST(ManipulabilitySets, SumSupportIsTheSumOfSupports) {
  // Half-balls with inward balls (setup.md's candidates): the sum's support in a direction
  // is the sum of the mapped sets' (vertex lists), and within the K-gon gap of the exact
  // support functions h_G(J^T u) (action_set_support.hpp).
  const Matrix J0 = (Matrix(4, 2) << 0.8, 0.1, -0.2, 0.5, 0.3, -0.4, 0.1, 0.9).finished();
  const Matrix J1 = (Matrix(4, 2) << 0.2, -0.6, 0.7, 0.3, -0.5, 0.2, 0.4, 0.4).finished();
  const ActionSet a = halfBall(2.0e-4, Vector2(1.0, 0.0), 5.0e-5);
  const ActionSet b = halfBall(2.0e-4, Vector2(0.0, -1.0), 5.0e-5);
  const int K = 32;
  const ManipulabilitySets sets =
      manipulabilitySets(twoMarkerQuery(J0, J1, a, b), {K, AffordanceSource::Support});
  const std::vector<Vector> points_a = supportPoints(a, sampleDirections(2, K));
  const std::vector<Vector> points_b = supportPoints(b, sampleDirections(2, K));
  const double gap_a = supportGapBound2(points_a), gap_b = supportGapBound2(points_b);
  for (int i = 0; i < 2; ++i) {
    const MarkerManipulabilitySets& m = sets.markers[i];
    const Matrix B0 = J0.middleRows(2 * i, 2), B1 = J1.middleRows(2 * i, 2);
    for (int k = 0; k < 24; ++k) {
      const double angle = 2 * kPi * (k + 0.37) / 24;
      const Vector u = Vector2(std::cos(angle), std::sin(angle));
      const double sum = maxDot(m.sum, u);
      EXPECT_NEAR(sum, maxDot(m.contact_sets[0], u) + maxDot(m.contact_sets[1], u),
                  1e-12 * std::abs(sum) + 1e-18);
      const double exact =
          supportValue(a, B0.transpose() * u) + supportValue(b, B1.transpose() * u);
      const double gap = (B0.transpose() * u).norm() * gap_a + (B1.transpose() * u).norm() * gap_b;
      EXPECT_LE(sum, exact + 1e-15) << i << " " << k;
      EXPECT_GE(sum, exact - gap - 1e-15) << i << " " << k;
    }
  }
}

TEST(ManipulabilitySets, DirectionAndReachByHand) {
  const Matrix J0 = (Matrix(4, 2) << 1.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.5).finished();
  const Matrix J1 = (Matrix(4, 2) << 2.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0).finished();
  ActionSet disk;
  disk.radius = 1.0e-3;
  const AffordanceQuery q = twoMarkerQuery(J0, J1, disk, disk);
  const MinkowskiMetric metric(MinkowskiOptions{64, AffordanceSource::Support});
  const std::optional<ManipulabilitySets> sets = metric.manipulabilitySets(q);
  ASSERT_TRUE(sets.has_value());
  // w = dkappa/ds^T (-2 Q (kappa - kappa*)) = 2 Q s*: (2e-3, -8e-3 | 3e-3, 8e-3).
  EXPECT_NEAR(sets->markers[0].direction(0), 2.0e-3, 1e-18);
  EXPECT_NEAR(sets->markers[0].direction(1), -8.0e-3, 1e-18);
  EXPECT_NEAR(sets->markers[1].direction(0), 3.0e-3, 1e-18);
  EXPECT_NEAR(sets->markers[1].direction(1), 8.0e-3, 1e-18);
  // Marker 1 moves only with contact 0, as 0.5 times it: its sum is the disk of 0.5 mm and
  // contact 1's set a single point (J = 0), so its reach is 0.5 mm (K-gon: times cos(pi/K)
  // at worst, 0.12 % at K = 64).
  EXPECT_EQ(sets->markers[1].contact_measures[1], 0.0);
  EXPECT_NEAR(sets->markers[1].reach, 0.5e-3, 0.5e-3 * (1 - std::cos(kPi / 64)) + 1e-15);
  // Marker 0: the ellipse diag(2, 1) r plus the disk r; reach along w / |w| = h(u) =
  // r |diag(2, 1) u| + r |u| (exact), polygons within the K-gon bound below it.
  const Vector u = Vector2(2.0, -8.0).normalized();
  const double exact = 1.0e-3 * (Vector2(2.0 * u(0), u(1)).norm() + 1.0);
  EXPECT_LE(sets->markers[0].reach, exact + 1e-15);
  EXPECT_GE(sets->markers[0].reach, exact * std::cos(kPi / 64) - 1e-15);
}

}  // namespace
}  // namespace softafford::minkowski
