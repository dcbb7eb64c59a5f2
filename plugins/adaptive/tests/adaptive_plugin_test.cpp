// The `adaptive` plugin loaded by name (SoftAfford::testing): its schema's errors, the probing
// phase on a known linear plant (J_hat = the plant's Jacobian after 2 d l steps), the one-step
// prediction and metrics, and the negative control (setup.md's J_hat = ones stalls where the
// probe converges).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "adaptive_controller.hpp"
#include "softafford/config_error.hpp"
#include "softafford/testing/control_input_builder.hpp"
#include "softafford/testing/plugin_loader.hpp"

namespace softafford::adaptive {
namespace {

std::shared_ptr<Controller> load(const std::string& yaml) {
  static softafford::testing::PluginLoader plugins({ADAPTIVE_PLUGIN_DIR});
  return plugins.create<Controller>(yaml, "controller");
}

std::string errorOf(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(AdaptivePlugin, IsModelFreeAndNamesItsMetrics) {
  auto controller = load("plugin: adaptive\n");
  EXPECT_FALSE(controller->requiresModel());
  controller->reset(2, 2, 2);
  EXPECT_EQ(controller->metricNames(), (std::vector<std::string>{"updates", "estimate_residual_m",
                                                                 "clipped_contacts", "probing"}));
}

TEST(AdaptivePlugin, BadParametersAreErrorsAtTheirKey) {
  EXPECT_NE(errorOf("plugin: adaptive\ngain: 0\n").find("controller.gain (adaptive): expected > 0"),
            std::string::npos)
      << errorOf("plugin: adaptive\ngain: 0\n");
  const std::string normalized =
      errorOf("plugin: adaptive\nupdate: normalized\nupdate_gain: 2.5\n");
  EXPECT_NE(
      normalized.find("snippet.yaml:3:14: error: controller.update_gain (adaptive): expected < 2"),
      std::string::npos)
      << normalized;
  const std::string probe = errorOf("plugin: adaptive\ninitial_estimate: ones\nprobe_size: 1e-4\n");
  EXPECT_NE(probe.find("controller.probe_size (adaptive): applies to initial_estimate: probe only"),
            std::string::npos)
      << probe;
  const std::string choice = errorOf("plugin: adaptive\ninitial_estimate: zeros\n");
  EXPECT_NE(choice.find("ones, identity, probe"), std::string::npos) << choice;
}

// A linear plant s' = s + J a (2 contacts, 2 markers, 2D), the task kappa = s (multi-point).
struct LinearPlant {
  Matrix J;
  Vector s, target;
  LinearPlant() {
    std::mt19937 rng(7);
    std::normal_distribution<double> n01;
    J = Matrix::NullaryExpr(4, 4, [&] { return 0.15 * n01(rng); });
    J.diagonal().array() += 0.6;
    s = (Vector(4) << 0.03, 0.09, 0.07, 0.09).finished();
    target = s + (Vector(4) << -2e-3, 2e-3, 2e-3, 2e-3).finished();
  }
  ControlInput input(int step, const Vector& previous) const {
    return softafford::testing::ControlInputBuilder(2, 2)
        .step(step)
        .markers(s)
        .features(s, target, Vector::Ones(4), Matrix::Identity(4, 4))
        .previousAction(previous)
        .maxActionNorm(2e-4)
        .build();
  }
};

struct LoopFigures {
  double loss0 = 0.0, loss = 0.0;
  double max_prediction_error = 0.0;  // |kappa(k+1) - predicted at k| after the probes, m
  std::vector<double> metrics;
};

LoopFigures runOn(Controller& controller, LinearPlant plant, int steps) {
  controller.reset(2, 2, 2);
  LoopFigures run;
  run.loss0 = 0.5 * (plant.s - plant.target).squaredNorm();
  Vector previous = Vector::Zero(4), predicted;
  for (int k = 0; k < steps; ++k) {
    if (k > 9)
      run.max_prediction_error = std::max(run.max_prediction_error, (plant.s - predicted).norm());
    const Vector a = controller.computeAction(plant.input(k, previous));
    predicted = controller.predictedFeatures();
    EXPECT_EQ(predicted.size(), 4);
    plant.s += plant.J * a;
    previous = a;
  }
  run.loss = 0.5 * (plant.s - plant.target).squaredNorm();
  run.metrics = controller.lastMetrics();
  return run;
}

TEST(AdaptivePlugin, ProbesEachActionCoordinateThenKnowsThePlant) {
  auto controller = load("plugin: adaptive\n");
  LinearPlant plant;
  controller->reset(2, 2, 2);
  Vector previous = Vector::Zero(4);
  // 2 d l = 8 probe steps: +-2e-4 m (the bound) along coordinate 0, 0, 1, 1, ...
  for (int k = 0; k < 8; ++k) {
    const Vector a = controller->computeAction(plant.input(k, previous));
    Vector expected = Vector::Zero(4);
    expected(k / 2) = k % 2 == 0 ? 2e-4 : -2e-4;
    EXPECT_EQ(a, expected) << "step " << k;
    EXPECT_EQ(controller->lastMetrics()[3], 1.0);  // probing
    plant.s += plant.J * a;
    previous = a;
  }
  // Step 8 completes the last column: J_hat is the plant's (central differences of a linear
  // map: exact to rounding, measured 1e-16) and the law runs.
  const Vector a = controller->computeAction(plant.input(8, previous));
  const auto& adaptive = dynamic_cast<const AdaptiveController&>(*controller);
  EXPECT_LT((adaptive.baseline().jacobianEstimate() - plant.J).norm(), 1e-12);
  EXPECT_EQ(controller->lastMetrics()[0], 4.0);  // four columns measured
  EXPECT_EQ(controller->lastMetrics()[3], 0.0);
  // The law's action, gain 1 (the default): -J^T (s - s*), each contact clipped to 2e-4 m.
  const Vector law = -plant.J.transpose() * (plant.s - plant.target);
  EXPECT_GT(law.head(2).norm(), 2e-4);
  EXPECT_NEAR(a.head(2).norm(), 2e-4, 1e-18);
  // J_hat is J to rounding: measured 1e-17 m off; bound 1e-15.
  EXPECT_LT((a.head(2) - law.head(2) * (2e-4 / law.head(2).norm())).norm(), 1e-15);
  EXPECT_EQ(controller->lastMetrics()[2], 2.0);  // both contacts clipped
  // predictedFeatures = kappa + dkappa/ds J_hat a = s + J a: the plant's next state.
  EXPECT_LT((controller->predictedFeatures() - (plant.s + plant.J * a)).norm(), 1e-15);
}

TEST(AdaptivePlugin, ProbeConvergesWhereSetupMdsOnesStall) {
  // Defaults (probe, gain 1, raw update): the loss goes to rounding; the one-step predictions
  // after the probes are exact (linear plant). Measured: loss 8e-6 -> 2e-33, prediction
  // error 2e-17 m.
  auto probe = load("plugin: adaptive\n");
  const LoopFigures good = runOn(*probe, LinearPlant{}, 300);
  EXPECT_LT(good.loss, 1e-12 * good.loss0) << good.loss;
  EXPECT_LT(good.max_prediction_error, 1e-12);
  // Negative control, setup.md's estimate (ones) with the same gain: the actions stay on the
  // all-ones direction; measured loss 83 % of the start after 300 steps; bound 50 %.
  auto ones = load("plugin: adaptive\ninitial_estimate: ones\n");
  const LoopFigures bad = runOn(*ones, LinearPlant{}, 300);
  EXPECT_GT(bad.loss, 0.5 * bad.loss0) << bad.loss / bad.loss0;
  std::printf("probe: loss %.3e -> %.3e, prediction error %.3e; ones: %.3f of the start\n",
              good.loss0, good.loss, good.max_prediction_error, bad.loss / bad.loss0);
}

// A frame with an invalid marker (held at its last position) gives no update, neither at that
// step nor at the next (whose motion starts from the held value).
TEST(AdaptivePlugin, MotionOfAnInvalidMarkerIsNotLearned) {
  auto controller = load("plugin: adaptive\ninitial_estimate: identity\n");
  LinearPlant plant;
  controller->reset(2, 2, 2);
  auto input = [&](int k, const Vector& previous, bool valid) {
    return softafford::testing::ControlInputBuilder(2, 2)
        .step(k)
        .markers(plant.s)
        .markerValid({true, valid})
        .features(plant.s, plant.target, Vector::Ones(4), Matrix::Identity(4, 4))
        .previousAction(previous)
        .maxActionNorm(2e-4)
        .build();
  };
  Vector a = controller->computeAction(input(0, Vector::Zero(4), true));
  plant.s += plant.J * a;
  a = controller->computeAction(input(1, a, true));
  EXPECT_EQ(controller->lastMetrics()[0], 1.0);  // one update
  plant.s += plant.J * a;
  a = controller->computeAction(input(2, a, false));
  EXPECT_EQ(controller->lastMetrics()[0], 1.0);
  plant.s += plant.J * a;
  a = controller->computeAction(input(3, a, true));
  EXPECT_EQ(controller->lastMetrics()[0], 1.0);
  plant.s += plant.J * a;
  controller->computeAction(input(4, a, true));
  EXPECT_EQ(controller->lastMetrics()[0], 2.0);
}

}  // namespace
}  // namespace softafford::adaptive
