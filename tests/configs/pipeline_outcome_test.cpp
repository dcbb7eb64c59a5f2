// The shipped pipelines run to their end through the CLI, and their outcome figures are the
// measured ones: steps, the plant's TRUE final features (summary.json true_final_kappa, from
// the simulated world's noise-free markers, not only the measured ones the stop criterion
// saw), marker RMSE and the largest strain. Each bound is the measured value with a stated
// margin that a regression (a slower, less accurate or more straining run) would cross.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace softafford {
namespace {

struct Outcome {
  test::CliResult cli;
  YAML::Node summary;
};

Outcome runToTheEnd(const std::string& config, const std::vector<std::string>& extra = {}) {
  Outcome r;
  const std::string dir = test::freshDir("outcome");
  std::vector<std::string> args = {"run", std::string(PROJECT_CONFIG_DIR) + "/" + config, "--out",
                                   dir};
  args.insert(args.end(), extra.begin(), extra.end());
  r.cli = test::runCli(args, 900);
  r.summary = test::readJson(dir + "/summary.json");
  std::printf("%s\n", r.cli.out.c_str());
  return r;
}

double at(const YAML::Node& node, const char* key) {
  return node[key].as<double>();
}

TEST(PretensionJt, AchievesTheTaskWithItsMeasuredFigures) {
  const Outcome r = runToTheEnd("paper/pretension_jt.yaml");
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = r.summary["steps"].as<int>();
  const YAML::Node truth = r.summary["true_final_kappa"], target = r.summary["target_kappa"];
  ASSERT_TRUE(truth && truth.size() == 3) << "summary.json has no true_final_kappa";
  double worst = 0.0;
  for (std::size_t i = 0; i < 3; ++i)
    worst = std::max(worst, std::abs(truth[i].as<double>() - target[i].as<double>()));
  std::printf("steps %d, true feature error %.3e m, max strain %.4f\n", steps, worst,
              at(r.summary, "max_strain"));
  // Measured (seed 1): 387 steps (seeds 2, 3: 351, 367); bound 350-425.
  EXPECT_GE(steps, 350);
  EXPECT_LE(steps, 425);
  // The stop criterion saw the noisy markers (sigma 10 um) within 0.1 mm; the plant's true
  // features are within it too: measured errors 8.5e-6, 1.7e-5, 7.6e-5 m; bound 1e-4 m.
  EXPECT_LT(worst, 1e-4);
  // Largest area ratio (near the tools): measured 1.8742; bound +-0.02.
  EXPECT_NEAR(at(r.summary, "max_strain"), 1.874, 0.02);
}

// The world's solver failures are counted in summary.json (the warning says so): with one
// Newton iteration to 1e-14 m every substep fails (4 control steps x 5 substeps = 20); as
// configured (20 iterations to 1e-9 m) none does. Four steps do not achieve the task (exit 1).
// With world.fail_on_unconverged the first failing substep is a runtime fault (exit 3).
TEST(WorldSolver, UnconvergedSubstepsAreCountedInTheSummary) {
  const std::vector<std::string> short_run = {"--set", "max_steps=4"};
  const Outcome as_configured = runToTheEnd("paper/strain_limit_adaptive.yaml", short_run);
  ASSERT_EQ(as_configured.cli.status, 1) << as_configured.cli.err;
  EXPECT_EQ(as_configured.summary["unconverged_world_steps"].as<int>(), 0);
  std::vector<std::string> failing = short_run;
  failing.insert(failing.end(), {"--set", "world.model.step.iterations=1", "--set",
                                 "world.model.step.tolerance=1e-14"});
  const Outcome r = runToTheEnd("paper/strain_limit_adaptive.yaml", failing);
  ASSERT_EQ(r.cli.status, 1) << r.cli.err;
  EXPECT_EQ(r.summary["unconverged_world_steps"].as<int>(), 20);
  EXPECT_NE(r.cli.err.find("unconverged_world_steps"), std::string::npos) << r.cli.err;
  // world.fail_on_unconverged: the first such substep is a runtime fault (exit 3) instead.
  failing.insert(failing.end(), {"--set", "world.fail_on_unconverged=true"});
  const Outcome fault = runToTheEnd("paper/strain_limit_adaptive.yaml", failing);
  EXPECT_EQ(fault.cli.status, 3) << fault.cli.err;
  EXPECT_NE(fault.cli.err.find("did not converge"), std::string::npos) << fault.cli.err;
}

TEST(LiverRetraction, AchievesTheTaskWithItsMeasuredFigures) {
  const Outcome r = runToTheEnd("liver/liver_retraction_jt.yaml");
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = r.summary["steps"].as<int>();
  std::printf("steps %d, marker RMSE %.3e m (true %.3e m), max strain %.4f\n", steps,
              at(r.summary, "marker_rmse_m"), at(r.summary, "true_marker_rmse_m"),
              at(r.summary, "max_strain"));
  // Measured (seed 1, the plant on the finer mesh with nu 0.45): 170 steps, bound 155-187
  // (the speed bound alone needs 73: the target is 7.3 cm away at 1 mm per step).
  EXPECT_GE(steps, 155);
  EXPECT_LE(steps, 187);
  // The stop criterion (each coordinate within 0.5 mm) allows an RMSE up to 0.87 mm;
  // measured 0.21 mm, bound 0.3 mm. This world has no sensor noise: measured = true.
  EXPECT_LT(at(r.summary, "true_marker_rmse_m"), 3e-4);
  EXPECT_NEAR(at(r.summary, "marker_rmse_m"), at(r.summary, "true_marker_rmse_m"), 1e-12);
  // Largest volume ratio of the plant (next to the tool node): measured 1.9903; bound
  // +-0.05.
  EXPECT_NEAR(at(r.summary, "max_strain"), 1.990, 0.05);
}

}  // namespace
}  // namespace softafford
