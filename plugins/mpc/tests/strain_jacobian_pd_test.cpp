// What the plugin wiring will compute, on the PD model of the pre-tension scene: the strain
// Jacobian S = (d eps / dq) J against central finite differences of the model's quasi-static
// solves, and one MPC step whose prediction is checked against the model's response.
#include <gtest/gtest.h>

#include "mpc_solver.hpp"
#include "pretension_scene.hpp"

namespace softafford::mpc {
namespace {

Matrix finiteDifferenceStrainJacobian(pd::PdModel& m, double h) {
  const Vector q0 = m.positions();
  const Vector zero = Vector::Zero(q0.size());
  Vector eps_plus, eps_minus;
  Matrix S(0, 0);
  for (int k = 0; k < 4; ++k) {
    Vector a = Vector::Zero(4);
    a(k) = h;
    m.setState(q0, zero);
    m.solveStatic(a);
    m.strain(StrainMeasure::AreaRatio, eps_plus);
    m.setState(q0, zero);
    m.solveStatic(-a);
    m.strain(StrainMeasure::AreaRatio, eps_minus);
    if (S.size() == 0) S.resize(eps_plus.size(), 4);
    S.col(k) = (eps_plus - eps_minus) / (2 * h);
  }
  m.setState(q0, zero);
  return S;
}

TEST(StrainJacobianOnPd, ModelStrainGradientTimesJacobianMatchesFiniteDifferences) {
  testing::PretensionScene scene = testing::makePretensionScene(1);
  pd::PdModel& m = *scene.model;
  const Matrix& S = scene.problem.strain->jacobian;
  ASSERT_EQ(S.rows(), 200);
  const Matrix fd = finiteDifferenceStrainJacobian(m, 1e-6);
  const double scale = fd.cwiseAbs().maxCoeff();
  const double error = (S - fd).cwiseAbs().maxCoeff();
  // Measured: max |S| 22 per m; max |S - FD| 1.8e-7 (8e-9 relative: the Jacobian's PCG
  // tolerance 1e-8, the static solves' 1e-10, step 1e-6 m); bound 1e-7 relative.
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(error, 1e-7 * scale) << "max |S - FD| = " << error << " of " << scale;
  // Negative control: the step-mode (inertial) Jacobian is not the quasi-static one.
  Matrix J_step;
  m.jacobian(JacobianMode::Step, J_step);
  Vector eps;
  SparseMatrix G;
  m.strain(StrainMeasure::AreaRatio, eps, &G);
  const double step_error = (strainActionJacobian(G, J_step) - fd).cwiseAbs().maxCoeff();
  // Measured 13.6 per m (0.62 of max |S|); bound 0.1 of max |S|.
  EXPECT_GT(step_error, 0.1 * scale) << step_error;
}

TEST(StrainJacobianOnPd, OneMpcStepPredictsTheModelsResponse) {
  testing::PretensionScene scene = testing::makePretensionScene(3);
  pd::PdModel& m = *scene.model;
  const FunctionFeatures f = testing::pretensionFeatures(scene);
  const MpcResult r = MpcSolver().solve(scene.problem, f);
  ASSERT_GT(r.status, 0) << r.status_name;
  EXPECT_FALSE(r.infeasible_start);
  EXPECT_LT(r.cost, r.initial_cost);
  for (int c = 0; c < 2; ++c)
    EXPECT_LE(r.first_action.segment(2 * c, 2).norm(), 2e-4 * (1 + 1e-15));
  EXPECT_LE(r.first_action(0), 1e-12);   // contact 55: x <= 0
  EXPECT_GE(r.first_action(2), -1e-12);  // contact 98: x >= 0
  // Apply it to the model: the one-step prediction (kappa of s0 + M a0) against the features
  // of the model's new markers, the quantity issue 10 logs as tracking_error.
  m.solveStatic(r.first_action);
  const Vector kappa = f.value(m.markerPositions());
  const double tracking = (kappa - r.predicted_kappa).norm();
  const Vector kappa0 = f.value(scene.problem.markers);
  const double motion = (r.predicted_kappa - kappa0).norm();
  // Measured: tracking error 2.9e-7 m for a predicted feature change of 8.1e-5 m (the
  // linearisation's error); bound 1e-6 m.
  EXPECT_LT(tracking, 1e-6) << tracking << " vs change " << motion;
  EXPECT_GT(motion, 1e-5);
}

}  // namespace
}  // namespace softafford::mpc
