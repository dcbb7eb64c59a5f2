// The `adaptive` pipelines of configs/paper/ run end to end through the CLI, with their
// outcome figures from summary.json asserted near the measured values (seeds as stated).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cli_runner.hpp"

namespace softafford {
namespace {

struct Outcome {
  test::CliResult cli;
  YAML::Node summary;
};

Outcome run(const std::string& config, int seed, std::vector<std::string> extra = {}) {
  Outcome r;
  const std::string dir = test::freshDir("adaptive_run");
  std::vector<std::string> args = {"run",   std::string(PROJECT_CONFIG_DIR) + "/" + config,
                                   "--out", dir,
                                   "--set", "seed=" + std::to_string(seed)};
  args.insert(args.end(), extra.begin(), extra.end());
  r.cli = test::runCli(args, 600);
  r.summary = test::readJson(dir + "/summary.json");
  std::printf("%s seed %d: %s\n", config.c_str(), seed, r.cli.out.c_str());
  return r;
}

double at(const YAML::Node& node, const char* key) {
  return node[key].as<double>();
}

// Experiment 2's negative side: the adaptive law ignores the strain limit (det F <= 1.4) and
// the WORLD's largest area ratio goes above it. Measured (seed 1): achieved in 533 steps
// (bound 450-650), final loss 9.5e-9, max strain 1.7376 (above 1.4 from step ~80; bound
// 1.738 +- 0.03).
TEST(AdaptiveRuns, StrainLimitIsExceededByTheAdaptiveLaw) {
  const Outcome r = run("paper/strain_limit_adaptive.yaml", 1);
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  EXPECT_EQ(r.summary["plugins"]["controller"].as<std::string>(), "adaptive");
  EXPECT_FALSE(r.summary["plugins"]["model"].IsDefined());  // a pipeline without a model
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = r.summary["steps"].as<int>();
  EXPECT_GE(steps, 450);
  EXPECT_LE(steps, 650);
  EXPECT_LT(at(r.summary, "final_loss"), 2e-8);
  EXPECT_EQ(r.summary["strain_measure"].as<std::string>(), "area_ratio");
  EXPECT_GT(at(r.summary, "max_strain"), 1.4);
  EXPECT_NEAR(at(r.summary, "max_strain"), 1.738, 0.03);
}

// The multi-point pipelines (experiment 4) under adaptive and under mpc, 5 seeds each, run in
// plugins/mpc/tests/multi_point_comparison_test.cpp (ctest configs.run.multi_point.*).

// Negative control: setup.md's own settings (J_hat = ones, gain 10) on the 2D multi-point
// task do not converge (the actions stay on the all-ones direction). Measured after 300
// steps: marker RMSE 8.8e-4 m (1000 steps: 8.8e-4 m as well); bound above 5e-4 m.
TEST(AdaptiveRuns, SetupMdsInitialEstimateStallsOnMultiPoint) {
  const Outcome r =
      run("paper/multi_point_2d.yaml", 1,
          {"--set", "controller.use=adaptive", "--set", "controller.adaptive.initial_estimate=ones",
           "--set", "controller.adaptive.gain=10", "--set", "max_steps=300"});
  EXPECT_EQ(r.cli.status, 1) << r.cli.err;
  EXPECT_EQ(r.summary["plugins"]["controller"].as<std::string>(), "adaptive");
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "max_steps");
  EXPECT_GT(at(r.summary, "true_marker_rmse_m"), 5e-4);
}

// The update does the work (issue 28: with the Broyden update switched off every other
// adaptive claim still passed, the probes did it). J_hat starts as minus the identity
// (initial_estimate identity, initial_value -1: every action pushes its markers the wrong way)
// on the 2D multi-point task; Broyden's update (normalized, k = 0.5) learns the plant and
// converges, the same estimate frozen (update_min_action 1 m: no update) drives the markers
// away. Measured (seed 1): updated achieved in 160 steps (seeds 2, 3: 181, 185), true marker
// RMSE 5.1e-5 m, 2 s; frozen after 80 steps loss 6.07e-5 from 1.62e-6 (37 x; true RMSE 5.5 mm),
// 1.8 s (longer frozen runs deform the sheet so far that they take a minute). Bounds: 130-200
// steps, RMSE below 1e-4 m, the frozen loss above 10 x its start.
TEST(AdaptiveRuns, TheUpdateLearnsAPlantTheInitialEstimateGetsWrong) {
  const std::vector<std::string> wrong = {"--set", "controller.use=adaptive",
                                          "--set", "controller.adaptive.initial_estimate=identity",
                                          "--set", "controller.adaptive.initial_value=-1",
                                          "--set", "controller.adaptive.update=normalized",
                                          "--set", "controller.adaptive.update_gain=0.5"};
  std::vector<std::string> updated = wrong;
  updated.insert(updated.end(), {"--set", "max_steps=210"});
  const Outcome u = run("paper/multi_point_2d.yaml", 1, updated);
  ASSERT_EQ(u.cli.status, 0) << u.cli.err;
  EXPECT_EQ(u.summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = u.summary["steps"].as<int>();
  EXPECT_GE(steps, 130);
  EXPECT_LE(steps, 200);
  EXPECT_LT(at(u.summary, "true_marker_rmse_m"), 1e-4);
  std::vector<std::string> frozen = wrong;
  frozen.insert(frozen.end(),
                {"--set", "controller.adaptive.update_min_action=1.0", "--set", "max_steps=80"});
  const Outcome f = run("paper/multi_point_2d.yaml", 1, frozen);
  EXPECT_EQ(f.cli.status, 1) << f.cli.err;
  EXPECT_EQ(f.summary["stop_reason"].as<std::string>(), "max_steps");
  std::printf("updated: %d steps; frozen: loss %.3e from %.3e\n", steps,
              at(f.summary, "final_loss"), at(f.summary, "initial_loss"));
  EXPECT_GT(at(f.summary, "final_loss"), 10.0 * at(f.summary, "initial_loss"));
}

}  // namespace
}  // namespace softafford
