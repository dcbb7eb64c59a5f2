// Provable pruning of strain bounds: the rows dropped are exactly those whose margin exceeds
// the largest change the norm bound allows, and no plan within the norm bound reaches them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "strain_rows.hpp"

namespace softafford::mpc {
namespace {

TEST(StrainRows, PrunesExactlyTheRowsBeyondReach) {
  // One element, 2 contacts in 2D; only contact 0's x moves it: 100 per m. a_max = 1e-3 m, so
  // one step changes eps by at most 0.1. eps0 = 1.25: upper margin 0.15 -> step 0 pruned
  // (0.15 > 0.1), steps 1..9 kept; lower margin 0.65 -> steps 0..5 pruned, 6..9 kept.
  LinearStrain s;
  s.current = Vector::Constant(1, 1.25);
  s.jacobian = Matrix::Zero(1, 4);
  s.jacobian(0, 0) = 100.0;
  s.min = 0.6;
  s.max = 1.4;
  const StrainRows pruned = buildStrainRows(s, 1e-3, 2, 2, 10, true);
  EXPECT_EQ(pruned.rows(), 9 + 4);
  EXPECT_EQ(pruned.pruned, 1 + 6);
  EXPECT_EQ(pruned.step.front(), 1);
  EXPECT_TRUE(pruned.upper.front());
  EXPECT_NEAR(pruned.margin(0), 1.5, 1e-12);  // 0.15 / (1e-3 * 100)
  const StrainRows all = buildStrainRows(s, 1e-3, 2, 2, 10, false);
  EXPECT_EQ(all.rows(), 20);
  EXPECT_EQ(all.pruned, 0);
}

TEST(StrainRows, NoPlanWithinTheNormBoundReachesAPrunedRow) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal01;
  const int d = 2, l = 2, h = 5, elements = 60;
  const double a_max = 2e-4;
  LinearStrain s;
  s.jacobian.resize(elements, d * l);
  s.current.resize(elements);
  for (int e = 0; e < elements; ++e) {
    for (int k = 0; k < d * l; ++k) s.jacobian(e, k) = 100.0 * normal01(rng);
    s.current(e) = 1.0 + 0.15 * normal01(rng);
  }
  s.min = 0.7;
  s.max = 1.4;
  const StrainRows all = buildStrainRows(s, a_max, d, l, h, false);
  const StrainRows kept = buildStrainRows(s, a_max, d, l, h, true);
  ASSERT_EQ(all.rows(), 2 * elements * h);
  EXPECT_EQ(kept.rows() + kept.pruned, all.rows());
  EXPECT_GT(kept.pruned, all.rows() / 4);  // the test means something: many rows pruned
  std::vector<bool> is_kept(all.rows(), false);
  for (int r = 0; r < all.rows(); ++r)
    for (int k = 0; k < kept.rows(); ++k)
      if (kept.element[k] == all.element[r] && kept.step[k] == all.step[r] &&
          kept.upper[k] == all.upper[r])
        is_kept[r] = true;
  // Plans with every action at the norm bound, in random directions and aligned with each
  // row's own contact blocks (that row's worst case); the largest value of any pruned row
  // must stay below 0.
  double worst_pruned = -1e300;
  for (int trial = 0; trial < 2 * all.rows(); ++trial) {
    const int target = trial / 2;
    Vector step(d * l);
    for (int c = 0; c < l; ++c) {
      double norm = 0.0;
      for (int k = 0; k < d; ++k) {
        step(c * d + k) = trial % 2 ? all.direction(target, c * d + k) : normal01(rng);
        norm += step(c * d + k) * step(c * d + k);
      }
      norm = std::sqrt(norm);
      for (int k = 0; k < d; ++k) step(c * d + k) = norm > 0.0 ? step(c * d + k) / norm : 0.0;
    }
    for (int r = 0; r < all.rows(); ++r) {
      if (is_kept[r]) continue;
      const double value = all.direction.row(r).dot((all.step[r] + 1) * step) - all.margin(r);
      worst_pruned = std::max(worst_pruned, value);
    }
  }
  EXPECT_LT(worst_pruned, 0.0);
}

TEST(StrainRows, ComposesTheStrainJacobianFromTheModelsFactors) {
  // S = G J with G = d eps / dq sparse: a 2 x 3 example by hand.
  SparseMatrix G(2, 3);
  G.insert(0, 0) = 2.0;
  G.insert(1, 2) = -1.0;
  Matrix J(3, 2);
  J << 1, 2, 3, 4, 5, 6;
  const Matrix S = strainActionJacobian(G, J);
  Matrix expected(2, 2);
  expected << 2, 4, -5, -6;
  EXPECT_EQ(S, expected);
  EXPECT_THROW(strainActionJacobian(G, Matrix::Zero(2, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace softafford::mpc
