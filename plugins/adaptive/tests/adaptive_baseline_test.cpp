// AdaptiveBaseline: the law's numbers, and a closed loop on a linear plant s' = s + J a.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "adaptive_baseline.hpp"

namespace softafford::adaptive {
namespace {

TEST(AdaptiveBaseline, LawIsGainTimesTransposeSaturatedPerContact) {
  // One contact, one marker in 2D: J = diag(1, 2), dL/ds = (1e-5, 1e-5) m, gain 10:
  // -10 J^T dL/ds = (-1e-4, -2e-4), norm 2.24e-4 > 2e-4: scaled onto the bound.
  Matrix J(2, 2);
  J << 1, 0, 0, 2;
  const Vector dL = (Vector(2) << 1e-5, 1e-5).finished();
  const Vector a = adaptiveAction(J, dL, 10.0, 2e-4, 2);
  EXPECT_NEAR(a.norm(), 2e-4, 1e-18);
  EXPECT_NEAR(a(0), -2e-4 / std::sqrt(5.0), 1e-18);
  EXPECT_NEAR(a(1), -4e-4 / std::sqrt(5.0), 1e-18);
  // Two contacts: each clipped on its own (the second is inside the bound).
  Matrix J2 = Matrix::Zero(2, 4);
  J2.block(0, 0, 2, 2) = J;
  J2.block(0, 2, 2, 2) = 0.05 * Matrix::Identity(2, 2);
  const Vector a2 = adaptiveAction(J2, dL, 10.0, 2e-4, 2);
  EXPECT_NEAR(a2.head(2).norm(), 2e-4, 1e-18);
  EXPECT_NEAR(a2(2), -5e-6, 1e-18);
}

// Plant: 2 contacts, 2 markers in 2D, s' = s + J_true a; task kappa = s (multi-point),
// Q = I, target 2 mm away per coordinate. Runs `steps` steps; returns the loop's figures.
struct LoopOutcome {
  double loss0 = 0.0, loss = 0.0;
  double early_error = 0.0, late_error = 0.0;  // mean one-step tracking error, m
  bool actions_all_equal = true;   // every action's entries equal (the all-ones direction)
  bool last_two_opposite = false;  // a_k = -a_{k-1} at the end (a two-cycle)
  int updates = 0;
};

LoopOutcome runLoop(AdaptiveSettings settings, int steps) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n01;
  Matrix J_true = Matrix::NullaryExpr(4, 4, [&] { return 0.15 * n01(rng); });
  J_true.diagonal().array() += 0.8;
  Vector s = (Vector(4) << 0.03, 0.09, 0.07, 0.09).finished();
  const Vector target = s + (Vector(4) << -2e-3, 2e-3, 2e-3, 2e-3).finished();
  AdaptiveBaseline controller(settings);
  controller.reset(2, 2, 2);
  Vector previous = Vector::Zero(4), before_previous = Vector::Zero(4), predicted;
  LoopOutcome out;
  out.loss0 = 0.5 * (s - target).squaredNorm();
  for (int k = 0; k < steps; ++k) {
    if (k > 0) {
      const double e = (s - predicted).norm();  // kappa = s: |kappa(k) - predicted at k-1|
      if (k <= 20) out.early_error += e / 20;
      if (k > steps - 20) out.late_error += e / 20;
    }
    const auto step = controller.step(s, previous, s, Matrix::Identity(4, 4), s - target);
    predicted = step.predicted_kappa;
    s += J_true * step.action;
    before_previous = previous;
    previous = step.action;
    if ((step.action.array() - step.action(0)).abs().maxCoeff() > 1e-15)
      out.actions_all_equal = false;
  }
  out.loss = 0.5 * (s - target).squaredNorm();
  out.last_two_opposite = previous.norm() > 1e-6 && (previous + before_previous).norm() < 1e-12;
  out.updates = controller.updates();
  return out;
}

TEST(AdaptiveBaseline, ClosedLoopWithAStableGainConvergesAndLearnsItsJacobian) {
  // Gain 1 (the unsaturated loop e' = (I - J_true J_hat^T) e is then contracting) from
  // J_hat = I; raw k = 1e5, |a_c| <= 2e-4 m as the authors.
  AdaptiveSettings settings;
  settings.gain = 1.0;
  settings.estimator.initial_identity = true;
  const LoopOutcome out = runLoop(settings, 300);
  // Measured: loss 8e-6 -> 0 (exactly, in double); tracking error 9.0e-5 m over the first
  // 20 steps, 0 over the last 20. Bounds: loss below 1e-12 of the start, late error below 1e-9
  // of the early one.
  EXPECT_LT(out.loss, 1e-12 * out.loss0) << "loss " << out.loss;
  EXPECT_GT(out.early_error, 1e-5);
  EXPECT_LT(out.late_error, 1e-9 * out.early_error) << out.early_error << " -> " << out.late_error;
  // Once the loop has converged the actions fall below min_action_norm (1e-12 m) and carry
  // no information: measured 46 updates of 299 steps.
  EXPECT_GE(out.updates, 40);
  EXPECT_LT(out.updates, 299);
}

TEST(AdaptiveBaseline, AuthorsGainOfTenEndsInATwoCycleAtTheActionBound) {
  // Gain 10 makes the unsaturated loop unstable (1 - 10 lambda(J J^T) < -1): near the target
  // the saturated law flips the action every step, a limit cycle of amplitude ~a_max: a
  // steady-state error, as the paper's Fig. 18 reports for this baseline.
  AdaptiveSettings settings;
  settings.estimator.initial_identity = true;
  const LoopOutcome out = runLoop(settings, 1000);
  // Measured: loss 8e-6 -> 1.1e-8 (1.4e-3 of the start), stuck; last two actions opposite.
  // Bounds: below 1e-2 of the start (it did approach), above 1e-9 (it did not converge).
  EXPECT_LT(out.loss, 1e-2 * out.loss0);
  EXPECT_GT(out.loss, 1e-9);
  EXPECT_TRUE(out.last_two_opposite);
}

TEST(AdaptiveBaseline, AllOnesInitialEstimateNeverLeavesTheAllOnesDirection) {
  // setup.md's J0 = ones: J_hat^T g is parallel to (1, 1, 1, 1) and every update adds r a^T
  // with such an a, so J_hat keeps equal columns and every action moves all contact
  // coordinates equally; this plant's target is not on that line, so the loss stalls.
  const LoopOutcome out = runLoop(AdaptiveSettings{}, 1000);
  EXPECT_TRUE(out.actions_all_equal);
  // Measured: loss 8e-6 -> 6.2e-6 (77 %); bound: above 70 % of the start.
  EXPECT_GT(out.loss, 0.7 * out.loss0);
}

}  // namespace
}  // namespace softafford::adaptive
