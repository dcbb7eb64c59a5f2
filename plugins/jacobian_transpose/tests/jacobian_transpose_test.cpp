// jacobian_transpose on the pd model: its loss gradient dL/da equals the one built from a
// finite-difference Jacobian of the model's solves, one step of the law lowers a distance
// task's loss by what the first-order prediction dL/da . a says (up to a second-order
// remainder), and actions respect their bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "jacobian_transpose.hpp"
#include "pd_model.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/node_selection.hpp"
#include "softafford/testing/jacobian_check.hpp"

namespace softafford::jacobian_transpose {
namespace {

constexpr double kDt = 0.01;

std::unique_ptr<pd::PdModel> authorsModel() {
  NodeList fixed;
  for (int i = 0; i <= 10; ++i) fixed.push_back(i);
  pd::PdSettings settings;
  settings.dt = kDt;
  // Solve steps exactly: the Step-mode Jacobian linearises the exact implicit step.
  settings.step = {pd::ForwardSolver::Newton, 50, 1e-13};
  auto model = std::make_unique<pd::PdModel>(makeRectangle(0.1, 0.1, 0.01), fixed, settings);
  model->setContacts({55, 98});
  std::vector<EmbeddedPoint> markers(2);
  markers[0] = {{93}, {1.0}};
  markers[1] = {{105}, {1.0}};
  model->setMarkers(markers);
  return model;
}

// The distance task: kappa = |s2 - s1| -> 1.1 |s2 - s1|(0), Q = 1.
struct DistanceTask {
  double target;
  double loss(const Vector& s) const {
    const double e = (s.segment(2, 2) - s.segment(0, 2)).norm() - target;
    return 0.5 * e * e;
  }
  ControlInput input(DeformationModel& model) const {
    const Vector s = model.markerPositions();
    const Vector diff = s.segment(2, 2) - s.segment(0, 2);
    const Vector u = diff / diff.norm();
    ControlInput in;
    in.dt = kDt;
    in.dimension = 2;
    in.contact_count = 2;
    in.markers = s;
    in.marker_valid = {true, true};
    in.kappa = Vector::Constant(1, diff.norm());
    in.kappa_target = Vector::Constant(1, target);
    in.weights = Vector::Ones(1);
    in.dkappa_ds = Matrix::Zero(1, 4);
    in.dkappa_ds.block(0, 0, 1, 2) = -u.transpose();
    in.dkappa_ds.block(0, 2, 1, 2) = u.transpose();
    in.loss = loss(s);
    in.model = &model;
    return in;
  }
};

DistanceTask taskFor(const DeformationModel& model) {
  const Vector s0 = model.markerPositions();
  return {1.1 * (s0.segment(2, 2) - s0.segment(0, 2)).norm()};
}

class JacobianTransposeModes : public ::testing::TestWithParam<JacobianMode> {};

// The markers' Jacobian ds/da at the model's current state by central differences of
// solveStatic(a) (Static) or step(a) (Step) from that state, h = 1 um; the model is returned
// to the state afterwards.
Matrix finiteDifferenceMarkerJacobian(pd::PdModel& model, JacobianMode mode) {
  const Vector q0 = model.positions(), v0 = model.velocities();
  auto markers_after = [&](const Vector& a) {
    model.setState(q0, v0);
    const SolveReport r = mode == JacobianMode::Static ? model.solveStatic(a) : model.step(a);
    EXPECT_TRUE(r.converged) << r.message;
    return model.markerPositions();
  };
  softafford::testing::JacobianCheckOptions options;
  options.absolute_step = 1e-6;
  const int columns = model.dimension() * model.contactCount();
  const Matrix numeric = softafford::testing::checkJacobian(markers_after, Vector::Zero(columns),
                                                            Matrix::Zero(4, columns), options)
                             .numeric;
  model.setState(q0, v0);
  return numeric;
}

TEST_P(JacobianTransposeModes, OneStepLowersTheLossAsPredicted) {
  const JacobianMode mode = GetParam();
  auto model = authorsModel();
  const DistanceTask task = taskFor(*model);
  JacobianTransposeOptions options;
  options.mode = mode;
  ControlInput in = task.input(*model);
  in.limits.max_action_norm = 1.0 * kDt;  // no clipping: the law itself
  // Probe dL/da with gain 1, then pick the gain whose predicted decrease is 5% of the loss:
  // small enough for the first-order prediction, large enough to measure.
  JacobianTransposeController probe(options);
  probe.computeAction(in);
  const double gradient_sq = probe.lastLossGradient().squaredNorm();
  ASSERT_GT(gradient_sq, 0.0);
  options.gain = 0.05 * in.loss / (kDt * gradient_sq);
  JacobianTransposeController controller(options);
  ASSERT_TRUE(controller.requiresModel());
  const double loss_before = in.loss;
  const Vector action = controller.computeAction(in);
  ASSERT_EQ(action.size(), 4);

  // The reference gradient, independent of the controller and of the model's Jacobian code:
  // dL/da = (ds/da)^T dL/ds with ds/da by finite differences of the model's solves and
  // dL/ds = (kappa - kappa*) dkappa/ds of the distance task.
  const Matrix marker_jacobian = finiteDifferenceMarkerJacobian(*model, mode);
  const Vector dL_ds = (in.kappa(0) - in.kappa_target(0)) * in.dkappa_ds.row(0).transpose();
  const Vector reference_gradient = marker_jacobian.transpose() * dL_ds;
  // Measured 2.9e-8 (static) and 4.9e-8 (step) relative, the accuracy of the differences;
  // bound 2e-7.
  const double gradient_error =
      (controller.lastLossGradient() - reference_gradient).norm() / reference_gradient.norm();
  EXPECT_LT(gradient_error, 2e-7);
  EXPECT_LT((action + options.gain * kDt * reference_gradient).norm(), 2e-7 * action.norm());
  const double predicted = reference_gradient.dot(action);  // first-order change of L
  ASSERT_LT(predicted, 0.0);
  EXPECT_NEAR(-predicted, 0.05 * loss_before, 1e-6 * loss_before);

  // The loss after the step, and after a step of a quarter of the action: the first-order
  // prediction's error is the second-order remainder, so it shrinks fourfold. Measured
  // -0.894 % (static) and -2.947 % (step), ratios 4.050 and 3.982; bounds 1.2 % / 3.5 % and
  // 4 +- 0.1.
  auto relative_prediction_error = [&](double scale) {
    model->setState(model->mesh().rest, Vector::Zero(model->positions().size()));
    const SolveReport report = mode == JacobianMode::Static ? model->solveStatic(scale * action)
                                                            : model->step(scale * action);
    EXPECT_TRUE(report.converged) << report.method << " " << report.iterations << " it, residual "
                                  << report.residual << ": " << report.message;
    const double change = task.loss(model->markerPositions()) - loss_before;
    EXPECT_LT(change, 0.0);
    return change / (scale * predicted) - 1.0;
  };
  const double error_full = relative_prediction_error(1.0);
  const double error_quarter = relative_prediction_error(0.25);
  std::printf(
      "%s: |dL/da - FD| %.2e relative; prediction error %.5f (full), %.5f (quarter), ratio "
      "%.4f\n",
      jacobianModeName(mode), gradient_error, error_full, error_quarter,
      error_full / error_quarter);
  EXPECT_LT(std::abs(error_full), mode == JacobianMode::Static ? 0.012 : 0.035);
  EXPECT_NEAR(error_full / error_quarter, 4.0, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Modes, JacobianTransposeModes,
                         ::testing::Values(JacobianMode::Static, JacobianMode::Step),
                         [](const auto& info) {
                           return std::string(jacobianModeName(info.param));
                         });

// predictedFeatures() = kappa + dkappa/ds Phi J a, against the same formula with ds/da from
// finite differences of the model's solves, and against the features the model reaches when
// it solves with the action (the first-order prediction's error is second order in a).
TEST(JacobianTranspose, PredictsTheFeaturesAfterItsActionToFirstOrder) {
  auto model = authorsModel();
  const DistanceTask task = taskFor(*model);
  JacobianTransposeOptions options;
  options.gain = 50.0;
  JacobianTransposeController controller(options);
  EXPECT_EQ(controller.predictedFeatures().size(), 0);  // nothing predicted yet
  ControlInput in = task.input(*model);
  in.limits.max_action_norm = 2e-4;
  const Vector action = controller.computeAction(in);
  const Vector predicted = controller.predictedFeatures();
  ASSERT_EQ(predicted.size(), 1);

  const Matrix marker_jacobian = finiteDifferenceMarkerJacobian(*model, JacobianMode::Static);
  const double reference_change = (in.dkappa_ds * marker_jacobian * action)(0);
  ASSERT_GT(std::abs(reference_change), 1e-6);
  // Measured 2.0e-9 relative (the differences' accuracy); bound 2e-7 as above.
  const double change = predicted(0) - in.kappa(0);
  EXPECT_NEAR(change, reference_change, 2e-7 * std::abs(reference_change));

  // The model's own solve with the action: measured |kappa - predicted| = 1.5e-10 m, 0.0125 %
  // of the predicted change (1.19e-6 m); with a quarter of the action the remainder is 1/16
  // of that (measured ratio 16.0): second order.
  auto distance_after = [&](double scale) {
    model->setState(model->mesh().rest, Vector::Zero(model->positions().size()));
    EXPECT_TRUE(model->solveStatic(scale * action).converged);
    const Vector s = model->markerPositions();
    return (s.segment(2, 2) - s.segment(0, 2)).norm();
  };
  const double error_full = distance_after(1.0) - predicted(0);
  const double error_quarter = distance_after(0.25) - (in.kappa(0) + 0.25 * change);
  std::printf("prediction: change %.4e m (%.2e from FD), error %.3e (full), %.3e (quarter)\n",
              change, std::abs(change - reference_change) / std::abs(reference_change), error_full,
              error_quarter);
  EXPECT_LT(std::abs(error_full), 1e-3 * std::abs(change));
  EXPECT_NEAR(error_full / error_quarter, 16.0, 1.0);
}

TEST(JacobianTranspose, EachContactIsClippedToItsBound) {
  auto model = authorsModel();
  const DistanceTask task = taskFor(*model);
  JacobianTransposeOptions options;
  options.gain = 1e6;
  JacobianTransposeController controller(options);
  ControlInput in = task.input(*model);
  in.limits.max_action_norm = 0.02 * kDt;  // the bound the pipeline hands the controller
  const Vector action = controller.computeAction(in);
  const Vector& g = controller.lastLossGradient();
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(action.segment(2 * c, 2).norm(), 0.02 * kDt, 1e-15);
    // Clipping keeps the direction of -dL/da_c.
    EXPECT_NEAR(action.segment(2 * c, 2).normalized().dot(-g.segment(2 * c, 2).normalized()), 1.0,
                1e-12);
  }
  in.limits.max_action_norm = 5e-5;  // a tighter limit
  const Vector limited = controller.computeAction(in);
  for (int c = 0; c < 2; ++c) EXPECT_NEAR(limited.segment(2 * c, 2).norm(), 5e-5, 1e-15);
}

TEST(JacobianTranspose, WithoutAModelItFails) {
  JacobianTransposeController controller(JacobianTransposeOptions{});
  ControlInput in;
  in.dimension = 2;
  in.contact_count = 1;
  EXPECT_THROW(controller.computeAction(in), RuntimeFault);
}

}  // namespace
}  // namespace softafford::jacobian_transpose
