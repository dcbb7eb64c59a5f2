// The example controller's pipeline (examples/custom_controller/pretension_dls.yaml) runs to
// its end through the CLI with the example plugin on --plugin-path, and its outcome figures
// are the measured ones. Same task, model, plant, noise and seed as
// configs/paper/pretension_jt.yaml (jacobian_transpose: 387 steps, pipeline_outcome_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli_runner.hpp"

namespace softafford {
namespace {

TEST(PretensionDls, AchievesTheTaskWithItsMeasuredFigures) {
  const std::string dir = test::freshDir("example_dls");
  const test::CliResult cli =
      test::runCli({"run", std::string(EXAMPLE_DIR) + "/pretension_dls.yaml", "--plugin-path",
                    EXAMPLE_PLUGIN_DIR, "--out", dir},
                   600);
  std::printf("%s\n", cli.out.c_str());
  ASSERT_EQ(cli.status, 0) << cli.err;
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  EXPECT_EQ(summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = summary["steps"].as<int>();
  const double final_loss = summary["final_loss"].as<double>();
  const YAML::Node truth = summary["true_final_kappa"], target = summary["target_kappa"];
  ASSERT_TRUE(truth && truth.size() == 3) << "summary.json has no true_final_kappa";
  double worst = 0.0;
  for (std::size_t i = 0; i < 3; ++i)
    worst = std::max(worst, std::abs(truth[i].as<double>() - target[i].as<double>()));
  std::printf("steps %d, final loss %.3e, true feature error %.3e m, max strain %.4f\n", steps,
              final_loss, worst, summary["max_strain"].as<double>());
  // Measured (seed 1): 133 steps (seeds 2, 3: 133, 133; damping 0.001-0.02: 131-138);
  // bound 125-145, far below jacobian_transpose's 350-425 on the same task.
  EXPECT_GE(steps, 125);
  EXPECT_LE(steps, 145);
  // Final loss (of the noisy measured markers): measured 2.2e-10 (seeds 2, 3: 1.4e-10,
  // 6.7e-10); bound 1e-9 (the stop criterion alone allows 1/2 (10 + 1 + 1) (1e-4)^2 = 6e-8).
  EXPECT_LT(final_loss, 1e-9);
  // The plant's true features: measured worst error 4.9e-6 m (seeds 2, 3: 5.0e-6, 1.1e-5);
  // bound 2e-5 m, five times tighter than the stop criterion's 0.1 mm.
  EXPECT_LT(worst, 2e-5);
  // Largest area ratio: measured 1.7696 (seeds 2, 3: 1.7600, 1.7608; jacobian_transpose:
  // 1.874); bound +-0.02.
  EXPECT_NEAR(summary["max_strain"].as<double>(), 1.770, 0.02);
}

}  // namespace
}  // namespace softafford
