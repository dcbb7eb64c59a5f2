// MpcSolver against independent references: closed-form least squares, the scaled direction
// of an active norm bound, projections onto binding half-spaces and strain bounds (each with
// the unconstrained answer as negative control), a horizon with a known plan, and the
// discount's limits.
#include <gtest/gtest.h>

#include <cstdio>

#include <Eigen/Cholesky>

#include <random>
#include <stdexcept>

#include "mpc_solver.hpp"
#include "softafford/config_error.hpp"
#include "test_features.hpp"

namespace softafford::mpc {
namespace {

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<Index>(v.size()));
  Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

// Two contacts in 2D, each moving "its" marker one to one (M = I), kappa = s, Q = I: the
// loss is 1/2 |s0 + a - s*|^2, so the optimum is the target offset g projected onto the
// feasible set.
MpcProblem directProblem(const Vector& g, double a_max) {
  MpcProblem p;
  p.dimension = 2;
  p.contact_count = 2;
  p.max_action_norm = a_max;
  p.markers = vec({0.02, 0.05, 0.08, 0.05});
  p.marker_jacobian = Matrix::Identity(4, 4);
  p.kappa_target = p.markers + g;
  p.weights = Vector::Ones(4);
  return p;
}

const FunctionFeatures kIdentity = testing::linearFeatures(Matrix::Identity(4, 4), Vector::Zero(4));

TEST(MpcSolver, UnconstrainedLinearFeaturesGiveTheLeastSquaresStep) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  MpcProblem p;
  p.dimension = 2;
  p.contact_count = 2;
  p.max_action_norm = 1.0;  // far away: the norm bound is inactive
  p.markers = vec({0.02, 0.05, 0.08, 0.05});
  p.marker_jacobian = Matrix::NullaryExpr(4, 4, [&] { return 0.5 * n01(rng); });
  p.marker_jacobian.diagonal().array() += 1.0;
  const Matrix A = Matrix::NullaryExpr(5, 4, [&] { return n01(rng); });
  const Vector c = Vector::NullaryExpr(5, [&] { return 0.01 * n01(rng); });
  const FunctionFeatures f = testing::linearFeatures(A, c);
  p.weights = vec({1.0, 2.0, 0.5, 3.0, 1.5});
  p.kappa_target = A * p.markers + c + Vector::NullaryExpr(5, [&] { return 1e-3 * n01(rng); });
  // Reference: a* = -(K^T Q K)^{-1} K^T Q r0, K = A M, r0 = kappa(s0) - kappa*.
  const Matrix K = A * p.marker_jacobian;
  const Vector r0 = A * p.markers + c - p.kappa_target;
  const Vector expected = -(K.transpose() * p.weights.asDiagonal() * K)
                               .ldlt()
                               .solve(K.transpose() * p.weights.asDiagonal() * r0);
  const MpcResult r = MpcSolver().solve(p, f);
  // K^T Q K has condition number 5.6e3 here. Measured relative error 2.8e-7 (SLSQP stops on
  // ftol_rel 1e-12); bound 1e-6.
  EXPECT_LT((r.first_action - expected).norm(), 1e-6 * expected.norm())
      << r.status_name << " after " << r.evaluations << " evaluations";
  EXPECT_GT(r.status, 0);
  EXPECT_FALSE(r.budget_hit);
  EXPECT_EQ(r.active_constraints, 0);
  const Vector kappa_next = A * (p.markers + p.marker_jacobian * expected) + c;
  EXPECT_LT((r.predicted_kappa - kappa_next).norm(), 1e-7 * r0.norm());
  // o = 5 > d*l = 4: the least-squares residual stays; the cost is its loss.
  const Vector r_min = K * expected + r0;
  const double cost_min = 0.5 * r_min.dot(p.weights.cwiseProduct(r_min));
  EXPECT_NEAR(r.cost, cost_min, 1e-9 * cost_min);
  EXPECT_LT(r.cost, 0.2 * r.initial_cost);  // measured 7.1e-7 vs 3.7e-6

  // Over a horizon of 3 the least-squares point is reached in the first step and then held.
  p.horizon = 3;
  p.discount = 0.8;
  const MpcResult r3 = MpcSolver().solve(p, f);
  // Measured 3.8e-12 m and 4.1e-11 m (|a*| = 2.9e-3 m); bound 1e-7 |a*|.
  EXPECT_LT((r3.first_action - expected).norm(), 1e-7 * expected.norm());
  EXPECT_LT(r3.actions.tail(8).norm(), 1e-7 * expected.norm());
}

TEST(MpcSolver, ActiveNormBoundGivesTheScaledDirection) {
  // Contact 0 wants (3, 4) * 1e-4 (norm 5e-4 > a_max = 2e-4): a_max times its direction.
  // Contact 1 wants (-1, 0) * 1e-4, inside the bound: exactly that.
  const double a_max = 2e-4;
  const MpcProblem p = directProblem(vec({3e-4, 4e-4, -1e-4, 0.0}), a_max);
  const MpcResult r = MpcSolver().solve(p, kIdentity);
  const Vector expected = vec({0.6 * a_max, 0.8 * a_max, -1e-4, 0.0});
  // Measured 3.4e-16 m; bound 1e-12 m (5e-9 of a_max).
  EXPECT_LT((r.first_action - expected).norm(), 1e-12) << r.first_action.transpose();
  EXPECT_EQ(r.active_constraints, 1);
  EXPECT_LE(r.max_violation, 1e-7);
}

TEST(MpcSolver, BindingHalfSpaceProjectsTheAction) {
  // Contact 0 on a left edge may only move outward or along it: x <= 0 is inward-forbidden
  // here as x >= 0 -> normal (-1, 0), offset 0. It wants (-3, 1) * 1e-4: the projection onto
  // x >= 0 is (0, 1e-4), inside the norm bound.
  const double a_max = 2e-4;
  MpcProblem p = directProblem(vec({-3e-4, 1e-4, 0.0, 1e-4}), a_max);
  const MpcResult free = MpcSolver().solve(p, kIdentity);
  p.half_spaces.push_back({0, vec({-1.0, 0.0}), 0.0});
  const MpcResult r = MpcSolver().solve(p, kIdentity);
  // Measured 2.4e-17 m; bound 1e-12 m.
  EXPECT_LT((r.first_action - vec({0.0, 1e-4, 0.0, 1e-4})).norm(), 1e-12)
      << r.first_action.transpose();
  EXPECT_GE(r.active_constraints, 1);
  // Negative control: without the half-space, contact 0 moves to negative x (the scaled
  // direction, x = -a_max * 3 / sqrt(10) = -1.9e-4 m).
  EXPECT_NEAR(free.first_action(0), -a_max * 3.0 / std::sqrt(10.0), 1e-12);
}

LinearStrain strainWithOneHotElement(int elements) {
  std::mt19937 rng(9);
  std::normal_distribution<double> n01;
  LinearStrain s;
  s.current = Vector::Constant(elements, 1.0);
  s.jacobian = Matrix::NullaryExpr(elements, 4, [&] { return 50.0 * n01(rng); });
  // Element 0: det F = 1.3, grows 100 per m of contact 0's x only.
  s.current(0) = 1.3;
  s.jacobian.row(0) = vec({100.0, 0.0, 0.0, 0.0}).transpose();
  s.min = 0.6;
  s.max = 1.35;
  return s;
}

TEST(MpcSolver, BindingStrainBoundStopsTheStretch) {
  // Contact 0 wants (1e-3, 3e-4) with a_max = 2e-3 (inactive). Element 0's bound allows
  // 1.3 + 100 a_x <= 1.35, so a_x <= 5e-4: the answer is (5e-4, 3e-4). 199 other elements
  // with margins 0.35/0.4 and |S_e| ~ 100/m cannot bind within 2e-3 of motion... most of their
  // rows are pruned, provably.
  MpcProblem p = directProblem(vec({1e-3, 3e-4, 0.0, 0.0}), 2e-3);
  const MpcResult free = MpcSolver().solve(p, kIdentity);
  p.strain = strainWithOneHotElement(200);
  const MpcResult r = MpcSolver().solve(p, kIdentity);
  // Measured 2.4e-18 m; bound 1e-12 m.
  EXPECT_LT((r.first_action - vec({5e-4, 3e-4, 0.0, 0.0})).norm(), 1e-12)
      << r.first_action.transpose() << " " << r.status_name;
  const double eps_after = 1.3 + 100.0 * r.first_action(0);
  EXPECT_NEAR(eps_after, 1.35, 1e-10);
  EXPECT_GE(r.active_constraints, 1);
  EXPECT_GT(r.strain_rows_pruned, 0);
  EXPECT_FALSE(r.infeasible_start);
  // Negative control: the same problem without the bound stretches element 0 to 1.4.
  EXPECT_NEAR(1.3 + 100.0 * free.first_action(0), 1.4, 1e-10);

  // Over three steps the bound holds on the cumulative motion: x-motion in total <= 5e-4.
  p.horizon = 3;
  p.discount = 0.9;
  const MpcResult r3 = MpcSolver().solve(p, kIdentity);
  double total_x = 0.0;
  for (int i = 0; i < 3; ++i) total_x += r3.actions(4 * i);
  EXPECT_LE(1.3 + 100.0 * total_x, 1.35 + 1e-9);
  EXPECT_NEAR(r3.first_action(0), 5e-4, 1e-12);  // measured 2e-19
}

TEST(MpcSolver, HorizonPlanMatchesTheKnownGreedyPlan) {
  // One contact moving one marker (M = I), target 3.5 a_max along x. Every predicted step's
  // loss is minimised by getting as close as the norm bound lets it, so the optimal plan for
  // h = 5 is [a, a, a, a/2, 0] (x) with cost 1/2 (2.5a)^2 + alpha/2 (1.5a)^2 + alpha^2/2
  // (0.5a)^2.
  const double a = 2e-4, alpha = 0.5;
  MpcProblem p;
  p.dimension = 2;
  p.contact_count = 1;
  p.horizon = 5;
  p.discount = alpha;
  p.max_action_norm = a;
  p.markers = vec({0.05, 0.1});
  p.marker_jacobian = Matrix::Identity(2, 2);
  p.kappa_target = p.markers + vec({3.5 * a, 0.0});
  p.weights = Vector::Ones(2);
  const FunctionFeatures f = testing::linearFeatures(Matrix::Identity(2, 2), Vector::Zero(2));
  const MpcResult r = MpcSolver().solve(p, f);
  const Vector expected_x = vec({a, a, a, 0.5 * a, 0.0});
  for (int i = 0; i < 5; ++i) {
    // Measured at most 3.7e-14 m; bound 1e-11 m (5e-8 of a_max).
    EXPECT_NEAR(r.actions(2 * i), expected_x(i), 1e-11) << "step " << i;
    EXPECT_NEAR(r.actions(2 * i + 1), 0.0, 1e-11) << "step " << i;
  }
  const double expected_cost = 0.5 * std::pow(2.5 * a, 2) + alpha * 0.5 * std::pow(1.5 * a, 2) +
                               alpha * alpha * 0.5 * std::pow(0.5 * a, 2);
  EXPECT_NEAR(r.cost, expected_cost, 1e-9 * expected_cost);  // measured 4e-15 relative
}

TEST(MpcSolver, DiscountTradesTheFirstStepAgainstLaterOnes) {
  // Anisotropic weights, Q = diag(1, 100), target (12a, 0.5a): the greedy first step (h = 1)
  // spends much of a_max on y (a_0 = (0.896, 0.445) a); over a horizon of 10 with alpha = 1,
  // x-progress lost now is lost at every later step while y can be finished in the next, so
  // the first step goes more along x (measured (0.943, 0.333) a). A vanishing discount gives
  // back the h = 1 answer.
  const double a = 2e-4;
  MpcProblem p;
  p.dimension = 2;
  p.contact_count = 1;
  p.max_action_norm = a;
  p.markers = vec({0.05, 0.1});
  p.marker_jacobian = Matrix::Identity(2, 2);
  p.kappa_target = p.markers + vec({12.0 * a, 0.5 * a});
  p.weights = vec({1.0, 100.0});
  const FunctionFeatures f = testing::linearFeatures(Matrix::Identity(2, 2), Vector::Zero(2));
  const MpcResult greedy = MpcSolver().solve(p, f);
  p.horizon = 10;
  p.discount = 1e-9;
  const MpcResult myopic = MpcSolver().solve(p, f);
  p.discount = 1.0;
  const MpcResult planned = MpcSolver().solve(p, f);
  // Independent reference: the derivative-free COBYLA on the same problem.
  MpcSettings cobyla;
  cobyla.algorithm = NLOPT_LN_COBYLA;
  cobyla.xtol_rel = 1e-12;
  cobyla.ftol_rel = 1e-15;
  cobyla.max_evaluations = 20000;
  const MpcResult reference = MpcSolver(cobyla).solve(p, f);
  EXPECT_LT((myopic.first_action - greedy.first_action).norm(), 1e-6 * a);
  // Measured difference 0.12 a; bound 0.08 a.
  EXPECT_GT((planned.first_action - greedy.first_action).norm(), 0.08 * a)
      << planned.first_action.transpose() << " vs " << greedy.first_action.transpose();
  EXPECT_GT(planned.first_action(0), greedy.first_action(0));
  // Measured 1.9e-9 m (9.5e-6 a; the cost is flat to 1e-12 there); bound 3e-5 a.
  EXPECT_LT((planned.first_action - reference.first_action).norm(), 3e-5 * a)
      << reference.status_name;
  // Measured: the costs agree to 6.8e-10 relative; bound 5e-9.
  EXPECT_NEAR(planned.cost, reference.cost, 5e-9 * reference.cost);
}

TEST(MpcSolver, InfeasibleStartReducesTheWorstViolationFastest) {
  // Element 0 is already at 1.45 > 1.4 and shrinks only by moving contact 0 along -x
  // (100 per m): the fastest reduction is a = (-a_max, 0), to 1.45 - 100 a_max = 1.43.
  const double a_max = 2e-4;
  MpcProblem p = directProblem(vec({1e-3, 0.0, 0.0, 1e-4}), a_max);
  LinearStrain s = strainWithOneHotElement(20);
  s.current(0) = 1.45;
  s.max = 1.4;
  p.strain = s;
  const MpcResult r = MpcSolver().solve(p, kIdentity);  // the default: least violation
  EXPECT_TRUE(r.infeasible_start);
  EXPECT_TRUE(r.first_action.allFinite());
  // Measured errors below 1e-16; bounds 1e-12.
  EXPECT_NEAR(r.first_action(0), -a_max, 1e-12);
  EXPECT_NEAR(r.worst_violation_before, 0.05, 1e-12);
  EXPECT_NEAR(r.worst_violation_after, 0.03, 1e-12);
  EXPECT_EQ(r.predicted_kappa.size(), 4);

  // With the cost (recover_with_cost): the violation at most halfway from 0.05 to the least
  // reachable 0.03, i.e. <= 0.04, and the task's cost lower than the fastest plan's (the
  // target wants contact 0 at +x, against the recovery).
  MpcSettings with_cost;
  with_cost.recover_with_cost = true;
  const MpcResult c = MpcSolver(with_cost).solve(p, kIdentity);
  EXPECT_TRUE(c.infeasible_start);
  EXPECT_LE(c.worst_violation_after, 0.04 + 1e-9);
  EXPECT_LT(c.worst_violation_after, c.worst_violation_before);
  EXPECT_LE(c.max_violation, 1e-7);  // feasible for the relaxed bounds
  std::printf("recovery with cost: violation 0.05 -> %.4f, cost %.3e (fastest %.3e)\n",
              c.worst_violation_after, c.cost, r.cost);
  EXPECT_LT(c.cost, r.cost);
}

TEST(MpcSolver, EvaluationBudgetStillReturnsAFeasiblePlan) {
  // Stopped after 5 evaluations (of 32 to converge), the plan is the last iterate scaled
  // toward 0 until feasible: feasible, and most of the way to the optimum.
  MpcProblem p = directProblem(vec({1e-3, 3e-4, -2e-4, 1e-4}), 2e-4);
  p.horizon = 5;
  p.strain = strainWithOneHotElement(200);
  const MpcResult converged = MpcSolver().solve(p, kIdentity);
  MpcSettings settings;
  settings.max_evaluations = 5;
  const MpcResult r = MpcSolver(settings).solve(p, kIdentity);
  EXPECT_TRUE(r.budget_hit) << r.status_name;
  EXPECT_FALSE(converged.budget_hit);
  EXPECT_TRUE(r.scaled_down);
  EXPECT_LE(r.max_violation, 0.0);
  // Measured cost 1.007e-6 (converged 9.39e-7, no motion 2.85e-6); bound 1.2e-6.
  EXPECT_LT(r.cost, 1.2e-6);
  EXPECT_GT(r.cost, converged.cost);
}

TEST(MpcSolver, FeatureFaultsAndBadSizesAreReported) {
  const MpcProblem p = directProblem(vec({1e-3, 3e-4, 0.0, 0.0}), 2e-4);
  const FunctionFeatures failing(
      4, [](const Vector&) -> Vector { throw RuntimeFault("feature failed"); },
      [](const Vector&) -> Matrix { return Matrix::Identity(4, 4); });
  EXPECT_THROW(MpcSolver().solve(p, failing), RuntimeFault);
  MpcProblem bad = p;
  bad.marker_jacobian = Matrix::Identity(4, 2);
  EXPECT_THROW(MpcSolver().solve(bad, kIdentity), std::invalid_argument);
  bad = p;
  bad.horizon = 11;
  EXPECT_THROW(MpcSolver().solve(bad, kIdentity), std::invalid_argument);
  EXPECT_THROW(algorithmFromName("LD_LBFGS"), std::invalid_argument);
  EXPECT_EQ(algorithmFromName("LD_SLSQP"), NLOPT_LD_SLSQP);
}

TEST(MpcSolver, WarmStartIsThePreviousPlanShifted) {
  const Vector previous = vec({1, 2, 3, 4, 5, 6});  // 3 actions of 2
  EXPECT_EQ(shiftedWarmStart(previous, 2, 3), vec({3, 4, 5, 6, 5, 6}));
  EXPECT_EQ(shiftedWarmStart(previous, 2, 1), vec({3, 4}));
  EXPECT_EQ(shiftedWarmStart(Vector(), 2, 2), Vector::Zero(4));
}

}  // namespace
}  // namespace softafford::mpc
