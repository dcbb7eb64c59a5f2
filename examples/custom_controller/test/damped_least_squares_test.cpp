// Unit test of the example controller. The model (`pd`) and the feature (`distance`) are the
// installed plugins, created by name from YAML snippets; the controller is built both from
// its class and by name from this folder's plugin (softafford/testing/plugin_loader.hpp).
#include <gtest/gtest.h>

#include <softafford/config_error.hpp>
#include <softafford/deformation_model.hpp>
#include <softafford/feature_descriptor.hpp>
#include <softafford/testing/control_input_builder.hpp>
#include <softafford/testing/plugin_loader.hpp>

#include "damped_least_squares.hpp"

namespace {

using softafford::ControlInput;
using softafford::Vector;
using softafford::testing::ControlInputBuilder;
using softafford::testing::PluginLoader;

/// The pre-tension task of pretension_dls.yaml at rest: the authors' 121-node sheet, contacts
/// 55 and 98, markers 93 and 105, their distance to be `target_factor` times longer (0.1 %
/// by default, small enough for the linearisation to hold) with both markers on their line.
constexpr const char* kModel = R"(
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
)";

struct Pretension {
  explicit Pretension(double target_factor = 1.001)
      : model(plugins.create<softafford::DeformationModel>(kModel, "model")),
        distance(plugins.create<softafford::FeatureDescriptor>(
            "plugin: distance\nmarkers: [0, 1]\nline_deviation: true\nweights: [10.0]\n"
            "line_weight: 1.0\ntarget_factor: " +
                std::to_string(target_factor),
            "features[0]")) {
    model->setContacts({55, 98});
    model->setMarkers({{{93}, {1.0}}, {{105}, {1.0}}});
    distance->configure(2, 2);
  }
  ControlInput input(double max_action_norm = 0.0) {
    return ControlInputBuilder(2, 2)
        .model(*model)
        .feature(*distance)
        .maxActionNorm(max_action_norm)
        .build();
  }

  PluginLoader plugins{{EXAMPLE_PLUGIN_DIR}};  // this build folder, then the installed ones
  std::shared_ptr<softafford::DeformationModel> model;
  std::shared_ptr<softafford::FeatureDescriptor> distance;
};

example::DampedLeastSquaresController controller(double damping) {
  example::DampedLeastSquaresController c(
      softafford::testing::validatedSection(*example::dampedLeastSquaresSchema(),
                                            "damping: " + std::to_string(damping),
                                            "damped_least_squares", "controller"),
      softafford::PluginContext{});
  c.reset(2, 2, 2);
  return c;
}

double largestContactStep(const Vector& a) {
  return std::max(a.segment(0, 2).norm(), a.segment(2, 2).norm());
}

/// The feature error after the model's static solve with the undamped step, over the error
/// before it.
double remainingErrorAfterOneStep(double target_factor) {
  Pretension task(target_factor);
  const ControlInput input = task.input();
  const Vector a = controller(1e-6).computeAction(input);
  const double before = (input.kappa - input.kappa_target).norm();
  task.model->solveStatic(a);
  const Vector after = task.distance->value(task.model->markerPositions()) - input.kappa_target;
  std::printf("target x%.4f: feature error %.3e m -> %.3e m, largest contact step %.3e m\n",
              target_factor, before, after.norm(), largestContactStep(a));
  return after.norm() / before;
}

// The Gauss-Newton step with little damping reaches the target on the model itself, up to
// the linearisation error, which is second order: the remaining fraction shrinks in
// proportion to the step. Measured: 4.6e-2 of the error remains for a 0.1 % stretch (a
// 0.63 mm step), 4.7e-3 for 0.01 %; bounds 0.1 and 0.2 times the first (a wrong Jacobian
// leaves a fraction that does not shrink).
TEST(DampedLeastSquares, ItsStepReachesTheTargetOnTheModel) {
  const double large = remainingErrorAfterOneStep(1.001);
  const double small = remainingErrorAfterOneStep(1.0001);
  EXPECT_LT(large, 0.1);
  EXPECT_LT(small, 0.2 * large);
}

// The limit scales the whole action: the largest contact moves exactly the limit and the
// direction is that of the unlimited step.
TEST(DampedLeastSquares, ScalesTheWholeActionToTheLimit) {
  Pretension task;
  auto c = controller(0.1);
  const Vector free = c.computeAction(task.input());
  const double limit = 0.25 * largestContactStep(free);
  const Vector limited = c.computeAction(task.input(limit));
  EXPECT_NEAR(largestContactStep(limited), limit, 1e-12 * limit);
  EXPECT_NEAR(limited.dot(free) / (limited.norm() * free.norm()), 1.0, 1e-12);
  // A limit the step does not reach leaves it alone.
  EXPECT_EQ(c.computeAction(task.input(2.0 * largestContactStep(free))), free);
}

// Heavily damped, the step is gradient descent: a = -dL/da / lambda^2, dL/da from the
// model's adjoint vector-Jacobian product (an independent path to the same derivative).
// Measured relative difference 3.6e-5 at lambda = 100 (the neglected Jk^T Q Jk / lambda^2);
// bound 1e-4.
TEST(DampedLeastSquares, HeavilyDampedItIsGradientDescent) {
  Pretension task;
  const ControlInput input = task.input();
  const double lambda = 100.0;
  const Vector a = controller(lambda).computeAction(input);
  const Vector dL_dq = task.model->markerMatrix().transpose() * input.lossGradientMarkers();
  Vector dL_da;
  ASSERT_TRUE(
      task.model->vectorJacobianProduct(softafford::JacobianMode::Static, dL_dq, dL_da).converged);
  const Vector descent = -dL_da / (lambda * lambda);
  std::printf("relative difference to gradient descent %.3e\n",
              (a - descent).norm() / descent.norm());
  EXPECT_LT((a - descent).norm(), 1e-4 * descent.norm());
}

// Created by name from this folder's plugin, it computes the same action as the class.
TEST(DampedLeastSquares, LoadedByNameItIsTheSameController) {
  Pretension task;
  auto loaded =
      task.plugins.create<softafford::Controller>("plugin: damped_least_squares\ndamping: 0.1");
  EXPECT_TRUE(loaded->requiresModel());
  loaded->reset(2, 2, 2);
  EXPECT_EQ(loaded->computeAction(task.input()), controller(0.1).computeAction(task.input()));
  EXPECT_NE(loaded->lastStatus().find("scaled by 1.000"), std::string::npos)
      << loaded->lastStatus();
}

TEST(DampedLeastSquares, ZeroDampingIsAConfigErrorAtTheKey) {
  PluginLoader plugins({EXAMPLE_PLUGIN_DIR});
  try {
    plugins.create<softafford::Controller>("plugin: damped_least_squares\ndamping: 0.0",
                                           "controller");
    FAIL() << "expected ConfigError";
  } catch (const softafford::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("snippet.yaml:2:10: error: controller.damping "
                                         "(damped_least_squares)"),
              std::string::npos)
        << e.what();
  }
}

TEST(DampedLeastSquares, WithoutAModelItIsARuntimeFault) {
  Pretension task;
  ControlInput input = task.input();
  input.model = nullptr;
  EXPECT_THROW(controller(0.1).computeAction(input), softafford::RuntimeFault);
}

}  // namespace
