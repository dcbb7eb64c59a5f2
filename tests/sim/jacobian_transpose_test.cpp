// jacobian_transpose on the pd model: one step of the law lowers a distance task's loss by
// what its first-order prediction dL/da . a says, and actions respect their bound.
#include <gtest/gtest.h>

#include <cmath>

#include "jacobian_transpose.hpp"
#include "pd_model.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/node_selection.hpp"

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

TEST_P(JacobianTransposeModes, OneStepLowersTheLossAsPredicted) {
  const JacobianMode mode = GetParam();
  auto model = authorsModel();
  const DistanceTask task = taskFor(*model);
  JacobianTransposeOptions options;
  options.mode = mode;
  options.max_speed = 1.0;  // no clipping: the law itself
  const ControlInput in = task.input(*model);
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
  const Vector& gradient = controller.lastLossGradient();
  ASSERT_EQ(action.size(), 4);
  EXPECT_TRUE(action.isApprox(-options.gain * kDt * gradient, 1e-14));
  const double predicted = gradient.dot(action);  // first-order change of L
  ASSERT_LT(predicted, 0.0);
  EXPECT_NEAR(-predicted, 0.05 * loss_before, 1e-6 * loss_before);

  const SolveReport report =
      mode == JacobianMode::Static ? model->solveStatic(action) : model->step(action);
  ASSERT_TRUE(report.converged) << report.method << " " << report.iterations << " it, residual "
                                << report.residual << ": " << report.message;
  const double loss_after = task.loss(model->markerPositions());
  const double change = loss_after - loss_before;
  RecordProperty("action_norm_m", std::to_string(action.norm()));
  RecordProperty("relative_prediction_error", std::to_string(std::abs(change / predicted - 1.0)));
  EXPECT_LT(loss_after, loss_before);
  EXPECT_NEAR(change, predicted, 0.1 * std::abs(predicted))
      << "loss " << loss_before << " -> " << loss_after << ", predicted change " << predicted;
}

INSTANTIATE_TEST_SUITE_P(Modes, JacobianTransposeModes,
                         ::testing::Values(JacobianMode::Static, JacobianMode::Step),
                         [](const auto& info) {
                           return std::string(jacobianModeName(info.param));
                         });

TEST(JacobianTranspose, EachContactIsClippedToItsBound) {
  auto model = authorsModel();
  const DistanceTask task = taskFor(*model);
  JacobianTransposeOptions options;
  options.gain = 1e6;
  options.max_speed = 0.02;
  JacobianTransposeController controller(options);
  ControlInput in = task.input(*model);
  const Vector action = controller.computeAction(in);
  const Vector& g = controller.lastLossGradient();
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(action.segment(2 * c, 2).norm(), 0.02 * kDt, 1e-15);
    // Clipping keeps the direction of -dL/da_c.
    EXPECT_NEAR(action.segment(2 * c, 2).normalized().dot(-g.segment(2 * c, 2).normalized()), 1.0,
                1e-12);
  }
  in.limits.max_action_norm = 5e-5;  // the pipeline's limit is tighter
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
