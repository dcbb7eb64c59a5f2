// Experiment 4 (paper Figs. 14 and 18): the multi-point pipelines (configs/paper/
// multi_point_2d.yaml, kappa in R^8; multi_point_3d.yaml, R^12) under `mpc` and under
// `adaptive`, swapped with `--set controller.use=...`, 5 noise seeds each; every run converges
// (summary.json), and `softafford compare MPC --vs ADAPTIVE --json` shows MPC's mean feature
// tracking error lower by Welch's t-test (the paper's Fig. 14b). One ctest case per sheet, so
// the two run in parallel. Bounds are the measured values with stated margins.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace softafford {
namespace {

struct ControllerFigures {
  int min_steps, max_steps;
  double tracking_low, tracking_high;  // each run's tracking_error_mean, m
  double strain_low, strain_high;      // each run's max_strain (the world's det F)
  double max_final_loss;               // each run's final_loss, m^2
  double max_true_rmse;                // each run's true_marker_rmse_m, m
};

struct Expected {
  ControllerFigures mpc, adaptive;
  double mean_mpc, mean_adaptive;  // group means of tracking_error_mean, m (measured)
  double max_p;                    // Welch p bound
};

double at(const YAML::Node& node, const char* key) {
  return node[key].as<double>();
}

/// Runs `config` for seeds 1-5 with `controller.use=label`; asserts convergence; the run dirs.
std::vector<std::string> runFiveSeeds(const std::string& config, const std::string& label,
                                      const ControllerFigures& f) {
  std::vector<std::string> dirs;
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string dir = test::freshDir("multi_point_" + label);
    const test::CliResult cli =
        test::runCli({"run", std::string(PROJECT_CONFIG_DIR) + "/" + config, "--out", dir, "--set",
                      "seed=" + std::to_string(seed), "--set", "controller.use=" + label},
                     600);
    const YAML::Node s = test::readJson(dir + "/summary.json");
    EXPECT_EQ(cli.status, 0) << config << " " << label << " seed " << seed << ": " << cli.err;
    if (!s.IsMap()) {
      ADD_FAILURE() << "no summary.json for " << label << " seed " << seed;
      continue;
    }
    std::printf(
        "%s %s seed %d: steps %d, final loss %.3e, tracking_error_mean %.4e m, "
        "true marker rmse %.3e m\n",
        config.c_str(), label.c_str(), seed, s["steps"].as<int>(), at(s, "final_loss"),
        at(s, "tracking_error_mean"), at(s, "true_marker_rmse_m"));
    EXPECT_EQ(s["choices"]["controller"].as<std::string>(), label);
    EXPECT_EQ(s["plugins"]["controller"].as<std::string>(), label);
    EXPECT_EQ(s["stop_reason"].as<std::string>(), "feature_error_below") << label << seed;
    const int steps = s["steps"].as<int>();
    EXPECT_GE(steps, f.min_steps) << label << " seed " << seed;
    EXPECT_LE(steps, f.max_steps) << label << " seed " << seed;
    // The stop criterion is on noisy markers; the true markers' RMSE too (bounds per
    // controller and sheet, measured below).
    EXPECT_LT(at(s, "true_marker_rmse_m"), f.max_true_rmse) << label << " seed " << seed;
    EXPECT_LT(at(s, "final_loss"), f.max_final_loss) << label << " seed " << seed;
    EXPECT_GT(at(s, "tracking_error_mean"), f.tracking_low) << label << " seed " << seed;
    EXPECT_LT(at(s, "tracking_error_mean"), f.tracking_high) << label << " seed " << seed;
    EXPECT_GT(at(s, "max_strain"), f.strain_low) << label << " seed " << seed;
    EXPECT_LT(at(s, "max_strain"), f.strain_high) << label << " seed " << seed;
    dirs.push_back(dir);
  }
  return dirs;
}

void expectMpcTracksBetter(const std::string& config, const Expected& e) {
  const std::vector<std::string> mpc = runFiveSeeds(config, "mpc", e.mpc);
  const std::vector<std::string> adaptive = runFiveSeeds(config, "adaptive", e.adaptive);
  ASSERT_EQ(mpc.size(), 5u);
  ASSERT_EQ(adaptive.size(), 5u);
  std::vector<std::string> args = {"compare"};
  args.insert(args.end(), mpc.begin(), mpc.end());
  args.push_back("--vs");
  args.insert(args.end(), adaptive.begin(), adaptive.end());
  args.push_back("--json");
  const test::CliResult cli = test::runCli(args, 60);
  ASSERT_EQ(cli.status, 0) << cli.err;
  const YAML::Node json = YAML::Load(cli.out);
  EXPECT_EQ(json["groups"]["A"]["controllers"].as<std::string>(), "mpc");
  EXPECT_EQ(json["groups"]["B"]["controllers"].as<std::string>(), "adaptive");
  const YAML::Node w = json["welch"]["tracking_error_mean"];
  ASSERT_TRUE(w.IsMap()) << cli.out;
  ASSERT_TRUE(w["p"].IsScalar() && w["p"].Scalar() != "null") << cli.out;
  std::printf(
      "%s welch tracking_error_mean: mpc %.4e (sd %.2e), adaptive %.4e (sd %.2e), "
      "t %.3f, df %.2f, p %.3e\n",
      config.c_str(), at(w, "mean_a"), at(w, "sd_a"), at(w, "mean_b"), at(w, "sd_b"), at(w, "t"),
      at(w, "df"), at(w, "p"));
  EXPECT_EQ(w["n_a"].as<int>(), 5);
  EXPECT_EQ(w["n_b"].as<int>(), 5);
  EXPECT_LT(at(w, "mean_a"), at(w, "mean_b"));
  EXPECT_LT(at(w, "t"), 0.0);
  EXPECT_NEAR(at(w, "mean_a"), e.mean_mpc, 0.1 * e.mean_mpc);
  EXPECT_NEAR(at(w, "mean_b"), e.mean_adaptive, 0.1 * e.mean_adaptive);
  EXPECT_LT(at(w, "p"), e.max_p);
}

// 2D sheet, kappa in R^8. Measured, seeds 1-5 (about 15 s in all on this host):
//   mpc:      28, 28, 28, 27, 28 steps; final loss 3.3e-10 to 1.03e-9 (bound 2.5e-9); true
//             marker RMSE 6.7e-6 to 1.31e-5 m (bound 3e-5); tracking_error_mean
//             4.196, 4.368, 4.305, 4.208, 4.523e-5 m; max det F 1.146 to 1.152.
//   adaptive: 54, 58, 59, 54, 59 steps; final loss 4.4e-9 to 9.0e-9 (bound 1.5e-8); true
//             marker RMSE 4.9e-5 to 6.7e-5 m (bound 1e-4); tracking_error_mean
//             5.914, 5.955, 5.703, 5.609, 5.835e-5 m; max det F 1.128 to 1.132.
//   Welch: means 4.320e-5 vs 5.803e-5 m, t = -16.81, df = 7.95, p = 1.7e-7 (< 1e-3, Fig. 14b).
// The MPC's tracking error is close to the noise floor (two noisy marker vectors, 8
// coordinates at 10 um: sqrt(16) * 1e-5 = 4e-5 m).
TEST(MultiPointComparison, TwoD) {
  expectMpcTracksBetter("paper/multi_point_2d.yaml",
                        {{22, 36, 3.8e-5, 5.0e-5, 1.14, 1.16, 2.5e-9, 3e-5},
                         {40, 90, 5.0e-5, 6.6e-5, 1.12, 1.14, 1.5e-8, 1e-4},
                         4.320e-5,
                         5.803e-5,
                         1e-5});
}

// 3D sheet (surface with bending), kappa in R^12, adaptive with gain 0.4 (~ 1 / lambda_max of
// its probed J_hat, see multi_point_3d.yaml; with gain 1 seed 4 sat in a two-cycle at the
// action bound for 130 steps and p was 1.5e-3). Measured, seeds 1-5 (about 40 s in all):
//   mpc:      33 steps each; final loss 5.5e-10 to 1.16e-9 (bound 2.5e-9); true marker RMSE
//             1.04e-5 to 1.36e-5 m (bound 3e-5); tracking_error_mean 5.377, 5.163,
//             5.015, 5.375, 5.295e-5 m (noise floor sqrt(24) * 1e-5 = 4.9e-5 m); max det F
//             1.0994 to 1.1000.
//   adaptive: 66, 78, 59, 70, 78 steps; final loss 9.09e-9 to 1.11e-8 (bound 2e-8); true
//             marker RMSE 6.8e-5 to 7.2e-5 m (bound 1e-4); tracking_error_mean
//             8.377, 7.388, 8.469, 8.506, 7.911e-5 m; max det F 1.0908 to 1.0914.
//   Welch: means 5.245e-5 vs 8.130e-5 m, t = -12.83, df = 4.83, p = 6.4e-5 (< 1e-3, Fig. 14b).
TEST(MultiPointComparison, ThreeD) {
  expectMpcTracksBetter("paper/multi_point_3d.yaml",
                        {{26, 42, 4.6e-5, 6.0e-5, 1.095, 1.102, 2.5e-9, 3e-5},
                         {48, 110, 6.6e-5, 9.5e-5, 1.086, 1.096, 2e-8, 1e-4},
                         5.245e-5,
                         8.130e-5,
                         1e-3});
}

}  // namespace
}  // namespace softafford
