// Every key of the `mpc` schema reaches the solver: the plugin, loaded by name with one key set
// to a value other than its default, plans exactly what MpcSolver plans for the same problem
// built here by hand with that value (an independent path: the test's own MpcProblem and
// MpcSettings), and that answer differs from the default's. A key the plugin read but dropped
// (issue 28: `o.horizon = 1` or `o.discount = 1.0` forced in mpcOptionsFrom passed every
// test) makes the plugin plan the default's answer instead, and the first check fails.
// The scene: the pre-tension task on the pd model (contacts 55, 98, markers 93, 105), each
// side on its own model built the same way, so both Jacobians are computed from the same state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <softafford/controller.hpp>
#include <softafford/deformation_model.hpp>
#include <softafford/feature_descriptor.hpp>
#include <softafford/feature_function.hpp>
#include <softafford/testing/control_input_builder.hpp>
#include <softafford/testing/plugin_loader.hpp>

#include "descriptor_function.hpp"

#include "mpc_controller.hpp"
#include "mpc_solver.hpp"
#include "strain_rows.hpp"

namespace softafford::mpc {
namespace {

constexpr const char* kModel = R"(
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
)";
constexpr double kActionBound = 2e-4;  // m per contact per step

/// One key's case: the plugin's section, the strain limit of the scene (relative to the
/// strain after the pre-stretch) and what the key means for the hand-built problem.
struct KeyCase {
  std::string name;
  std::string yaml;  // appended to "plugin: mpc\n"
  int prestretch = 0;
  std::optional<double> strain_max_above;  // limits.strain_limit max = det F now + this
  std::function<void(MpcProblem&, MpcSettings&)> apply = [](MpcProblem&, MpcSettings&) {};
  JacobianMode jacobian = JacobianMode::Static;
  double strain_margin = 0.0;
};

using Apply = std::function<void(MpcProblem&, MpcSettings&)>;

KeyCase key(
    std::string name, std::string yaml, Apply apply = [](MpcProblem&, MpcSettings&) {}) {
  KeyCase c;
  c.name = std::move(name);
  c.yaml = std::move(yaml);
  c.apply = std::move(apply);
  return c;
}

/// The case on a scene pre-stretched 20 steps with the strain limit `above` det F now.
KeyCase stretched(KeyCase c, double above) {
  c.prestretch = 20;
  c.strain_max_above = above;
  return c;
}

struct Scene {
  explicit Scene(const KeyCase& c)
      : model(plugins.create<DeformationModel>(kModel, "model")),
        distance(plugins.create<FeatureDescriptor>(
            "plugin: distance\nmarkers: [0, 1]\nline_deviation: true\ntarget_factor: 1.10\n",
            "features[0]")),
        function(*distance) {
    model->setContacts({55, 98});
    model->setMarkers({{{93}, {1.0}}, {{105}, {1.0}}});
    distance->configure(2, 2);
    reference = model->markerPositions();
    Vector push(4);
    push << -2e-4, 0.0, 2e-4, 0.0;
    for (int k = 0; k < c.prestretch; ++k) model->solveStatic(push);
    ControlLimits limits;
    limits.max_action_norm = kActionBound;
    if (c.strain_max_above) {
      Vector eps;
      model->strain(StrainMeasure::AreaRatio, eps);
      limits.strain =
          StrainLimit{StrainMeasure::AreaRatio, 0.0, eps.maxCoeff() + *c.strain_max_above};
    }
    input = testing::ControlInputBuilder(2, 2)
                .model(*model)
                .reference(reference)
                .feature(*distance)
                .limits(limits)
                .build();
    input.features = &function;
  }

  testing::PluginLoader plugins;
  std::shared_ptr<DeformationModel> model;
  std::shared_ptr<FeatureDescriptor> distance;
  DescriptorFunction function;
  Vector reference;
  ControlInput input;
};

/// The plugin's plan for the case.
MpcResult pluginPlan(const KeyCase& c) {
  Scene scene(c);
  auto controller = scene.plugins.create<Controller>("plugin: mpc\n" + c.yaml, "controller");
  controller->reset(2, 2, 2);
  controller->computeAction(scene.input);
  return dynamic_cast<const MpcController&>(*controller).lastResult();
}

/// MpcSolver's plan for the problem the case describes, built here: M = Phi J from the
/// model, the features' target and weights, the defaults of the schema (horizon 3, discount
/// 0.9, SLSQP, 500 evaluations) unless the case changes them.
MpcResult solverPlan(const KeyCase& c) {
  Scene scene(c);
  Matrix J;
  scene.model->jacobian(c.jacobian, J);
  MpcProblem p;
  p.dimension = 2;
  p.contact_count = 2;
  p.horizon = 3;
  p.discount = 0.9;
  p.max_action_norm = kActionBound;
  p.markers = scene.input.markers;
  p.marker_jacobian = scene.model->markerMatrix() * J;
  p.kappa_target = scene.input.kappa_target;
  p.weights = scene.input.weights;
  if (scene.input.limits.strain) {
    LinearStrain strain;
    SparseMatrix gradient;
    scene.model->strain(StrainMeasure::AreaRatio, strain.current, &gradient);
    strain.jacobian = strainActionJacobian(gradient, J);  // S = G J (strain_rows_test)
    strain.min = scene.input.limits.strain->min + c.strain_margin;
    strain.max = scene.input.limits.strain->max - c.strain_margin;
    p.strain = std::move(strain);
  }
  MpcSettings settings;
  c.apply(p, settings);
  return MpcSolver(settings).solve(p, scene.function);
}

/// How far apart two plans are: infinite for plans of different lengths, else the larger of
/// the largest action difference (units of a_max) and the relative cost difference.
double planDistance(const MpcResult& a, const MpcResult& b) {
  if (a.actions.size() != b.actions.size()) return std::numeric_limits<double>::infinity();
  const double actions = (a.actions - b.actions).lpNorm<Eigen::Infinity>() / kActionBound;
  return std::max(actions, std::abs(a.cost - b.cost) / std::max(std::abs(b.cost), 1e-300));
}

/// The plugin matches the solver for the key's value (the plan, and the solver's own figures
/// exactly), and the solver's plans for the value and for `defaults` differ by far more (or,
/// `by_evaluations`, for an algorithm that reaches the same optimum: its evaluation count).
void expectKeyReachesTheSolver(const KeyCase& c, KeyCase defaults, bool by_evaluations = false) {
  const MpcResult plugin = pluginPlan(c);
  const MpcResult expected = solverPlan(c);
  defaults.prestretch = c.prestretch;
  defaults.strain_max_above = c.strain_max_above;
  const MpcResult fallback = solverPlan(defaults);
  const double match = planDistance(plugin, expected);
  const double effect = planDistance(expected, fallback);
  const double cost_change = std::abs(expected.cost - fallback.cost) / std::abs(fallback.cost);
  std::printf(
      "%-28s plugin vs solver %.1e; value vs default: plan %.3e, cost %.3e, %d vs %d "
      "evaluations\n",
      c.name.c_str(), match, effect, cost_change, expected.evaluations, fallback.evaluations);
  // Both sides run the same solver on the same numbers: measured 0 for every key; bound 1e-9.
  EXPECT_LT(match, 1e-9) << c.name;
  EXPECT_EQ(plugin.evaluations, expected.evaluations) << c.name;
  EXPECT_EQ(plugin.budget_hit, expected.budget_hit) << c.name;
  EXPECT_EQ(plugin.infeasible_start, expected.infeasible_start) << c.name;
  if (by_evaluations) {
    // LD_MMA: measured 296 evaluations against SLSQP's 18 for the same optimum (plans 4.5e-4
    // a_max apart); bound 5x.
    EXPECT_GT(expected.evaluations, 5 * fallback.evaluations) << c.name;
    return;
  }
  // Measured plan changes from 0.106 a_max (discount 1.0) up, the printout; bound 1e-2.
  EXPECT_GT(effect, 1e-2) << c.name;
}

const KeyCase kDefaults = key("defaults", "");

TEST(MpcKeys, DefaultsAreTheSchemasAndMatchTheSolver) {
  const MpcResult plugin = pluginPlan(kDefaults);
  const MpcResult expected = solverPlan(kDefaults);
  EXPECT_EQ(plugin.actions.size(), 12);  // horizon 3 x d l = 4
  EXPECT_LT(planDistance(plugin, expected), 1e-9);
}

TEST(MpcKeys, HorizonReachesTheSolver) {
  expectKeyReachesTheSolver(
      key("horizon: 5", "horizon: 5\n", [](MpcProblem& p, MpcSettings&) { p.horizon = 5; }),
      kDefaults);
  expectKeyReachesTheSolver(
      key("horizon: 1", "horizon: 1\n", [](MpcProblem& p, MpcSettings&) { p.horizon = 1; }),
      kDefaults);
}

TEST(MpcKeys, DiscountReachesTheSolver) {
  expectKeyReachesTheSolver(key("discount: 0.5", "discount: 0.5\n",
                                [](MpcProblem& p, MpcSettings&) { p.discount = 0.5; }),
                            kDefaults);
  expectKeyReachesTheSolver(key("discount: 1.0", "discount: 1.0\n",
                                [](MpcProblem& p, MpcSettings&) { p.discount = 1.0; }),
                            kDefaults);
  // The issue's example: horizon 5 with discount 0.5, against horizon 5 with the default 0.9.
  const KeyCase five =
      key("horizon: 5", "horizon: 5\n", [](MpcProblem& p, MpcSettings&) { p.horizon = 5; });
  expectKeyReachesTheSolver(key("horizon 5, discount 0.5", "horizon: 5\ndiscount: 0.5\n",
                                [](MpcProblem& p, MpcSettings&) {
                                  p.horizon = 5;
                                  p.discount = 0.5;
                                }),
                            five);
}

TEST(MpcKeys, SolverSettingsReachTheSolver) {
  expectKeyReachesTheSolver(key("algorithm: LD_MMA", "algorithm: LD_MMA\n",
                                [](MpcProblem&, MpcSettings& s) { s.algorithm = NLOPT_LD_MMA; }),
                            kDefaults, true);
  expectKeyReachesTheSolver(key("max_evaluations: 3", "max_evaluations: 3\n",
                                [](MpcProblem&, MpcSettings& s) { s.max_evaluations = 3; }),
                            kDefaults);
}

// A wall-clock budget cannot be compared to the evaluation: 1 ns stops NLopt at its first
// check (budget_hit, a handful of evaluations) where no budget never does (0 budget hits).
TEST(MpcKeys, MaxTimeStopsTheSolver) {
  const MpcResult timed = pluginPlan(key("max_time", "max_time: 1.0e-9\n"));
  const MpcResult free = pluginPlan(kDefaults);
  std::printf("max_time 1 ns: budget hit %d, %d evaluations (none: %d, %d)\n", timed.budget_hit,
              timed.evaluations, free.budget_hit, free.evaluations);
  EXPECT_TRUE(timed.budget_hit);
  EXPECT_FALSE(free.budget_hit);
  EXPECT_LT(timed.evaluations, free.evaluations);
}

TEST(MpcKeys, JacobianModeReachesTheModel) {
  KeyCase step = key("jacobian: step", "jacobian: step\n");
  step.jacobian = JacobianMode::Step;
  expectKeyReachesTheSolver(step, kDefaults);
}

// Pre-stretched 20 steps, the limit 3e-3 above det F now: a margin of 2e-3 leaves 1e-3 of it,
// which the plan's three steps (about 1.8e-3 each) reach.
TEST(MpcKeys, StrainMarginTightensTheLimit) {
  KeyCase margin = stretched(key("strain_margin: 2e-3", "strain_margin: 2.0e-3\n"), 3e-3);
  margin.strain_margin = 2e-3;
  expectKeyReachesTheSolver(margin, kDefaults);
}

// The limit 0.02 below det F now: an infeasible start either way; with_cost goes on with the
// task from the least-violation action.
TEST(MpcKeys, InfeasibleStartRecoveryReachesTheSolver) {
  expectKeyReachesTheSolver(
      stretched(key("infeasible_start: with_cost", "infeasible_start: with_cost\n",
                    [](MpcProblem&, MpcSettings& s) { s.recover_with_cost = true; }),
                -0.02),
      kDefaults);
}

HalfSpace halfSpace(int contact, double nx, double ny, double offset) {
  HalfSpace h;
  h.contact = contact;
  h.normal = (Vector(2) << nx, ny).finished();
  h.offset = offset;
  return h;
}

// The free plan moves contact 0 left and contact 1 right; each entry's key changes the plan.
TEST(MpcKeys, HalfSpaceEntriesReachTheSolver) {
  const KeyCase left =
      key("half_space 0 (-1, 0)", "half_spaces:\n  - {contact: 0, normal: [-1.0, 0.0]}\n",
          [](MpcProblem& p, MpcSettings&) { p.half_spaces = {halfSpace(0, -1.0, 0.0, 0.0)}; });
  expectKeyReachesTheSolver(left, kDefaults);
  // contact: 1, the normal (1, 0) forbids its motion to the right.
  expectKeyReachesTheSolver(
      key("half_space contact 1", "half_spaces:\n  - {contact: 1, normal: [1.0, 0.0]}\n",
          [](MpcProblem& p, MpcSettings&) { p.half_spaces = {halfSpace(1, 1.0, 0.0, 0.0)}; }),
      kDefaults);
  // normal (-1, 1) instead of (-1, 0): against the first entry.
  expectKeyReachesTheSolver(
      key("half_space normal", "half_spaces:\n  - {contact: 0, normal: [-1.0, 1.0]}\n",
          [](MpcProblem& p, MpcSettings&) { p.half_spaces = {halfSpace(0, -1.0, 1.0, 0.0)}; }),
      left);
  // offset 1e-4 m lets contact 0 move left by up to 1e-4 m: against offset 0.
  expectKeyReachesTheSolver(
      key("half_space offset",
          "half_spaces:\n  - {contact: 0, normal: [-1.0, 0.0], offset: 1.0e-4}\n",
          [](MpcProblem& p, MpcSettings&) { p.half_spaces = {halfSpace(0, -1.0, 0.0, 1e-4)}; }),
      left);
}

}  // namespace
}  // namespace softafford::mpc
