// The `mpc` controller plugin, loaded by name, on the real pd model (the authors' 121-node
// sheet) with the real `distance` feature: the pre-tension task (contacts 55, 98, markers 93,
// 105). Checked against independent computations: the prediction against Phi J a from the
// model's own Jacobian and against the model's quasi-static response, the strain bound
// against the model's strain after the action (with a negative control without the limit),
// the infeasible start, the half-spaces, and the faults and configuration errors.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <softafford/config_error.hpp>
#include <softafford/controller.hpp>
#include <softafford/deformation_model.hpp>
#include <softafford/feature_descriptor.hpp>
#include <softafford/feature_function.hpp>
#include <softafford/testing/control_input_builder.hpp>
#include <softafford/testing/plugin_loader.hpp>

#include "descriptor_function.hpp"

namespace softafford {
namespace {

using mpc::DescriptorFunction;
using testing::ControlInputBuilder;
using testing::PluginLoader;

constexpr const char* kModel = R"(
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
)";

constexpr double kActionBound = 2e-4;  // m per contact per step (0.02 m/s at 10 ms)

struct Pretension {
  Pretension()
      : model(plugins.create<DeformationModel>(kModel, "model")),
        distance(plugins.create<FeatureDescriptor>(
            "plugin: distance\nmarkers: [0, 1]\nline_deviation: true\ntarget_factor: 1.10\n",
            "features[0]")),
        function(*distance) {
    model->setContacts({55, 98});
    model->setMarkers({{{93}, {1.0}}, {{105}, {1.0}}});
    distance->configure(2, 2);
    reference = model->markerPositions();
  }
  /// Pushes both contacts apart quasi-statically by `steps` times 2e-4 m each.
  void prestretch(int steps) {
    Vector push(4);
    push << -2e-4, 0.0, 2e-4, 0.0;
    for (int k = 0; k < steps; ++k) model->solveStatic(push);
  }
  ControlInput input(std::optional<StrainLimit> strain = std::nullopt) {
    ControlLimits limits;
    limits.max_action_norm = kActionBound;
    limits.strain = strain;
    ControlInput in = ControlInputBuilder(2, 2)
                          .model(*model)
                          .reference(reference)
                          .feature(*distance)
                          .limits(limits)
                          .build();
    in.features = &function;
    return in;
  }
  std::shared_ptr<Controller> controller(const std::string& extra = "") {
    auto c = plugins.create<Controller>("plugin: mpc\nhorizon: 3\n" + extra, "controller");
    c->reset(2, 2, 2);
    return c;
  }
  double maxStrain() const {
    Vector eps;
    model->strain(StrainMeasure::AreaRatio, eps);
    return eps.maxCoeff();
  }

  PluginLoader plugins;
  std::shared_ptr<DeformationModel> model;
  std::shared_ptr<FeatureDescriptor> distance;
  DescriptorFunction function;
  Vector reference;
};

double largestContactStep(const Vector& a) {
  return std::max(a.segment(0, 2).norm(), a.segment(2, 2).norm());
}

TEST(MpcController, PredictsPhiJaAndTheModelFollows) {
  Pretension task;
  auto mpc = task.controller();
  EXPECT_TRUE(mpc->requiresModel());
  const ControlInput in = task.input();
  const Vector a = mpc->computeAction(in);
  ASSERT_EQ(a.size(), 4);
  // The task needs far more than one step: both contacts move at the bound.
  EXPECT_NEAR(largestContactStep(a), kActionBound, 1e-9);
  EXPECT_LE(largestContactStep(a), kActionBound * (1 + 1e-9));
  // The prediction is kappa(s0 + Phi J a), J from the model itself (independent path).
  Matrix J;
  task.model->jacobian(JacobianMode::Static, J);
  const Vector s1 = in.markers + task.model->markerMatrix() * J * a;
  const Vector predicted = mpc->predictedFeatures();
  ASSERT_EQ(predicted.size(), 3);
  EXPECT_LT((predicted - task.distance->value(s1)).norm(), 1e-12);
  // And the model's quasi-static response to a agrees with it to the linearisation error:
  // measured |kappa_model - kappa_predicted| 4.5e-8 m against a change of 4.8e-5 m.
  task.model->solveStatic(a);
  const Vector actual = task.distance->value(task.model->markerPositions());
  const double change = (predicted - in.kappa).norm();
  std::printf("feature change %.3e m, prediction error %.3e m\n", change,
              (actual - predicted).norm());
  EXPECT_GT(change, 4e-5);
  EXPECT_LT((actual - predicted).norm(), 1e-2 * change);
  // The loss decreased.
  const Vector e = actual - in.kappa_target;
  EXPECT_LT(0.5 * e.dot(in.weights.cwiseProduct(e)), in.loss);
  // Metrics: one value per name; solve time measured, no budget hit, no infeasible start.
  const auto names = mpc->metricNames();
  const auto values = mpc->lastMetrics();
  ASSERT_EQ(names.size(), values.size());
  ASSERT_EQ(names.size(), 8u);
  EXPECT_EQ(names[0], "solve_ms");
  EXPECT_GT(values[0], 0.0);
  EXPECT_GT(values[1], 0.0);           // evaluations
  EXPECT_EQ(values[5], 0.0);           // budget_hit
  EXPECT_EQ(values[6], 0.0);           // infeasible_start
  EXPECT_TRUE(std::isnan(values[7]));  // no strain limit: model strain not measured
  EXPECT_FALSE(mpc->lastStatus().empty());
}

// Stretched until det F is 1.096 (measured); a limit 5e-4 above it must hold after the next step on
// the model (up to the linearisation error), which the same step without the limit crosses.
TEST(MpcController, KeepsTheModelStrainWithinTheLimit) {
  StrainLimit limit{StrainMeasure::AreaRatio, 0.0, 0.0};
  Pretension free, bounded;
  free.prestretch(20);
  bounded.prestretch(20);
  const double before = bounded.maxStrain();
  std::printf("det F after the pre-stretch: %.4f\n", before);
  limit.max = before + 5e-4;
  auto unconstrained = free.controller();
  free.model->solveStatic(unconstrained->computeAction(free.input()));
  auto constrained = bounded.controller();
  bounded.model->solveStatic(constrained->computeAction(bounded.input(limit)));
  std::printf("det F after one step: free %.5f, limited to %.5f: %.5f\n", free.maxStrain(),
              limit.max, bounded.maxStrain());
  // Measured: free 1.09803 (the negative control crosses the limit by 1.4e-3); limited
  // 1.09665, 1e-5 over it (the linearisation error of one step), against 1.8e-3 of motion.
  EXPECT_GT(free.maxStrain(), limit.max + 1e-3);
  EXPECT_LT(bounded.maxStrain(), limit.max + 5e-5);
  const auto m = constrained->lastMetrics();
  EXPECT_NEAR(m[7], before, 1e-12);  // model_max_strain is the strain before the step
  EXPECT_GT(m[3], 0.0);              // active constraints
  EXPECT_EQ(m[6], 0.0);
}

TEST(MpcController, InfeasibleStartReducesTheWorstViolation) {
  Pretension task;
  task.prestretch(20);
  const double before = task.maxStrain();
  const StrainLimit limit{StrainMeasure::AreaRatio, 0.0, before - 0.02};
  auto mpc = task.controller();
  const Vector a = mpc->computeAction(task.input(limit));
  ASSERT_TRUE(a.allFinite());
  EXPECT_EQ(mpc->lastMetrics()[6], 1.0);
  EXPECT_NE(mpc->lastStatus().find("infeasible start"), std::string::npos);
  task.model->solveStatic(a);
  std::printf("infeasible start: det F %.5f -> %.5f (limit %.5f)\n", before, task.maxStrain(),
              limit.max);
  EXPECT_LT(task.maxStrain(), before - 1e-3);
}

TEST(MpcController, HalfSpacesBoundEveryContactsAction) {
  Pretension task;
  // The unconstrained step moves contact 0 (node 55, left edge) left (a_x < 0); the half-
  // plane -a_x <= 0 (normal (-1, 0)) forbids that.
  auto free = task.controller();
  const Vector a_free = free->computeAction(task.input());
  ASSERT_LT(a_free(0), -1e-5);
  auto mpc = task.controller("half_spaces:\n  - {contact: 0, normal: [-1.0, 0.0], offset: 0.0}\n");
  const Vector a = mpc->computeAction(task.input());
  EXPECT_GE(a(0), -1e-9);
  EXPECT_LE(largestContactStep(a), kActionBound * (1 + 1e-9));
}

TEST(MpcController, EvaluationBudgetIsCountedAndTheActionFeasible) {
  Pretension task;
  auto mpc = task.controller("max_evaluations: 1\n");
  // A budget of one evaluation: counted as a budget hit, the action still feasible.
  const Vector a0 = mpc->computeAction(task.input());
  EXPECT_EQ(mpc->lastMetrics()[5], 1.0);  // budget_hit
  EXPECT_TRUE(a0.allFinite());
  EXPECT_LE(largestContactStep(a0), kActionBound * (1 + 1e-9));
}

TEST(MpcController, FaultsNameTheirCause) {
  Pretension task;
  auto mpc = task.controller();
  ControlInput no_model = task.input();
  no_model.model = nullptr;
  EXPECT_THROW(
      {
        try {
          mpc->computeAction(no_model);
        } catch (const RuntimeFault& e) {
          EXPECT_NE(std::string(e.what()).find("no model"), std::string::npos) << e.what();
          throw;
        }
      },
      RuntimeFault);
  ControlInput no_bound = task.input();
  no_bound.limits.max_action_norm = 0.0;
  EXPECT_THROW(mpc->computeAction(no_bound), RuntimeFault);
  ControlInput no_features = task.input();
  no_features.features = nullptr;
  EXPECT_THROW(mpc->computeAction(no_features), RuntimeFault);
  auto tight = task.controller("strain_margin: 0.8\n");
  EXPECT_THROW(tight->computeAction(task.input(StrainLimit{StrainMeasure::AreaRatio, 0.0, 1.4})),
               RuntimeFault);
}

TEST(MpcController, ConfigurationErrorsAreLocated) {
  PluginLoader plugins;
  const auto message = [&](const std::string& yaml) -> std::string {
    try {
      plugins.create<Controller>("plugin: mpc\n" + yaml, "controller")->reset(2, 2, 2);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message("horizon: 11\n").find("controller.horizon"), std::string::npos);
  EXPECT_NE(message("discount: 0.0\n").find("controller.discount"), std::string::npos);
  const std::string algorithm = message("algorithm: LD_NOPE\n");
  EXPECT_NE(algorithm.find("controller.algorithm"), std::string::npos) << algorithm;
  EXPECT_NE(algorithm.find("LD_NOPE"), std::string::npos) << algorithm;
  const std::string contact = message("half_spaces:\n  - {contact: 2, normal: [1.0, 0.0]}\n");
  EXPECT_NE(contact.find("contact 2 is not an index"), std::string::npos) << contact;
  EXPECT_NE(contact.find(":3:"), std::string::npos) << contact;  // located at its line
  EXPECT_NE(message("half_spaces:\n  - {contact: 0, normal: [0.0, 0.0]}\n").find("non-zero"),
            std::string::npos);
}

}  // namespace
}  // namespace softafford
