// Every key of the `adaptive` schema reaches the law: the plugin, loaded by name with one key
// set, acts step for step as an AdaptiveController built here from AdaptiveSettings with that
// value (the test's own reading of the key), and that trajectory differs from the default's.
// A key read but dropped makes the plugin follow the default's trajectory and the first check
// fails. And the Broyden update itself: on a plant whose Jacobian changes after the probes,
// the updated estimate converges where the same estimate frozen does not (issue 28: switching
// the update off passed every test, the probes did the work).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "adaptive_controller.hpp"
#include "softafford/testing/control_input_builder.hpp"
#include "softafford/testing/plugin_loader.hpp"

namespace softafford::adaptive {
namespace {

constexpr double kBound = 2e-4;  // m per contact per step
constexpr int kSwitch = 20;      // the plant's Jacobian changes at this step

std::shared_ptr<Controller> load(const std::string& yaml) {
  static softafford::testing::PluginLoader plugins({ADAPTIVE_PLUGIN_DIR});
  return plugins.create<Controller>(yaml, "controller");
}

/// The schema's defaults as AdaptiveSettings: probe, gain 1, raw update k = 1e5 /m^2.
AdaptiveSettings schemaDefaults() {
  AdaptiveSettings s;
  s.gain = 1.0;
  s.max_action_norm = std::numeric_limits<double>::infinity();
  s.estimator.gain = 1e5;
  s.estimator.normalized = false;
  s.estimator.min_action_norm = 1e-12;
  s.estimator.initial_value = 1.0;
  s.estimator.initial_identity = false;
  s.probe = true;
  s.probe_size = 0.0;
  return s;
}

/// A linear plant s' = s + J a (2 contacts, 2 markers, 2D; the multi-point task kappa = s)
/// whose Jacobian turns at step kSwitch: each contact's action rotated by `turn` (rad) and
/// scaled by 1.5, so that the estimate from the probes is wrong from then on.
struct SwitchingPlant {
  Matrix J, J_after;
  Vector s, target;
  explicit SwitchingPlant(double turn = 1.2) {
    std::mt19937 rng(7);
    std::normal_distribution<double> n01;
    J = Matrix::NullaryExpr(4, 4, [&] { return 0.15 * n01(rng); });
    J.diagonal().array() += 0.6;
    Matrix R = Matrix::Zero(4, 4);
    const double c = std::cos(turn), sn = std::sin(turn);
    for (int k = 0; k < 2; ++k) R.block(2 * k, 2 * k, 2, 2) << c, -sn, sn, c;
    J_after = 1.5 * J * R;
    s = (Vector(4) << 0.03, 0.09, 0.07, 0.09).finished();
    target = s + (Vector(4) << -3e-3, 3e-3, 3e-3, 3e-3).finished();
  }
  ControlInput input(int step, const Vector& previous) const {
    return softafford::testing::ControlInputBuilder(2, 2)
        .step(step)
        .markers(s)
        .features(s, target, Vector::Ones(4), Matrix::Identity(4, 4))
        .previousAction(previous)
        .maxActionNorm(kBound)
        .build();
  }
  double loss() const { return 0.5 * (s - target).squaredNorm(); }
};

struct Trajectory {
  std::vector<Vector> actions;
  double loss0 = 0.0, loss = 0.0;
  double updates = 0.0;
};

Trajectory run(Controller& controller, int steps, double turn = 1.2) {
  SwitchingPlant plant(turn);
  controller.reset(2, 2, 2);
  Trajectory t;
  t.loss0 = plant.loss();
  Vector previous = Vector::Zero(4);
  for (int k = 0; k < steps; ++k) {
    const Vector a = controller.computeAction(plant.input(k, previous));
    plant.s += (k < kSwitch ? plant.J : plant.J_after) * a;
    previous = a;
    t.actions.push_back(a);
  }
  t.loss = plant.loss();
  t.updates = controller.lastMetrics()[0];
  return t;
}

/// Largest action difference over the run, units of the bound.
double distance(const Trajectory& a, const Trajectory& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.actions.size(); ++k)
    d = std::max(d, (a.actions[k] - b.actions[k]).lpNorm<Eigen::Infinity>() / kBound);
  return d;
}

constexpr int kSteps = 80;

/// The plugin with `yaml` acts as AdaptiveController(settings) does; `defaults` (a yaml) acts
/// differently.
void expectKeyReachesTheLaw(const std::string& yaml,
                            const std::function<void(AdaptiveSettings&)>& apply,
                            const std::string& defaults = "") {
  auto plugin = load("plugin: adaptive\n" + yaml);
  AdaptiveSettings settings = schemaDefaults();
  apply(settings);
  AdaptiveController expected(settings);
  auto fallback = load("plugin: adaptive\n" + defaults);
  const Trajectory p = run(*plugin, kSteps), e = run(expected, kSteps), f = run(*fallback, kSteps);
  std::string label = yaml;
  for (char& ch : label) ch = ch == '\n' ? ' ' : ch;
  std::printf("%-44s plugin vs settings %.2e, value vs default %.3e (loss %.2e, default %.2e)\n",
              label.c_str(), distance(p, e), distance(e, f), e.loss / e.loss0, f.loss / f.loss0);
  // The same law on the same numbers: measured 0 for every key; bound 1e-12.
  EXPECT_LT(distance(p, e), 1e-12) << yaml;
  // Measured effects from 0.38 of the bound (normalized update_gain 0.3 against 1) up, the
  // printout; bound 0.1.
  EXPECT_GT(distance(e, f), 0.1) << yaml;
}

TEST(AdaptiveKeys, DefaultsAreTheSchemas) {
  auto plugin = load("plugin: adaptive\n");
  AdaptiveController expected(schemaDefaults());
  EXPECT_EQ(distance(run(*plugin, kSteps), run(expected, kSteps)), 0.0);
}

TEST(AdaptiveKeys, EveryKeyReachesTheLaw) {
  expectKeyReachesTheLaw("gain: 0.5\n", [](AdaptiveSettings& s) { s.gain = 0.5; });
  expectKeyReachesTheLaw("update: normalized\n", [](AdaptiveSettings& s) {
    s.estimator.normalized = true;
    s.estimator.gain = 1.0;
  });
  expectKeyReachesTheLaw("update_gain: 1.0e6\n",
                         [](AdaptiveSettings& s) { s.estimator.gain = 1e6; });
  expectKeyReachesTheLaw(
      "update: normalized\nupdate_gain: 0.3\n",
      [](AdaptiveSettings& s) {
        s.estimator.normalized = true;
        s.estimator.gain = 0.3;
      },
      "update: normalized\n");
  // 1e-3 m is above every action (the bound 2e-4): no update after the probes.
  expectKeyReachesTheLaw("update_min_action: 1.0e-3\n",
                         [](AdaptiveSettings& s) { s.estimator.min_action_norm = 1e-3; });
  expectKeyReachesTheLaw("initial_estimate: identity\n", [](AdaptiveSettings& s) {
    s.probe = false;
    s.estimator.initial_identity = true;
  });
  expectKeyReachesTheLaw("initial_estimate: ones\n", [](AdaptiveSettings& s) { s.probe = false; });
  expectKeyReachesTheLaw(
      "initial_estimate: identity\ninitial_value: 0.5\n",
      [](AdaptiveSettings& s) {
        s.probe = false;
        s.estimator.initial_identity = true;
        s.estimator.initial_value = 0.5;
      },
      "initial_estimate: identity\n");
  expectKeyReachesTheLaw("probe_size: 1.0e-4\n", [](AdaptiveSettings& s) { s.probe_size = 1e-4; });
}

// The plant's Jacobian turns by 2 rad (and grows by half) after the probes: the probed
// estimate now points the actions 115 degrees off, against the task. Updated (Broyden's good
// update), the estimate follows and the loss goes to rounding; frozen (update_min_action above
// every action: no update), the loop crawls. Both from the same probes.
TEST(AdaptiveKeys, TheUpdatedEstimateConvergesWhereTheFrozenOneDoesNot) {
  auto updated = load("plugin: adaptive\nupdate: normalized\n");
  auto frozen = load("plugin: adaptive\nupdate: normalized\nupdate_min_action: 1.0\n");
  const Trajectory u = run(*updated, 300, 2.0), f = run(*frozen, 300, 2.0);
  std::printf("plant turned: updated loss %.3e of the start (%g updates), frozen %.3e (%g)\n",
              u.loss / u.loss0, u.updates, f.loss / f.loss0, f.updates);
  EXPECT_LT(u.loss, 1e-12 * u.loss0);
  EXPECT_GT(f.loss, f.loss0);
  EXPECT_EQ(f.updates, 4.0);  // the probes' four columns only
}

}  // namespace
}  // namespace softafford::adaptive
