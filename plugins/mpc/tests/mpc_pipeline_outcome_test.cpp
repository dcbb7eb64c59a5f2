// The MPC pipelines of the paper's closed-loop experiments (configs/paper/*_mpc.yaml,
// configs/liver/liver_retraction_mpc.yaml) run to their end through the CLI, with their
// outcome figures asserted from summary.json and log.csv: steps, the plant's TRUE final
// features (summary.json true_final_kappa, noise-free), and the WORLD's largest strain at
// every step (log.csv max_strain). Bounds are the measured values (seed 1) with stated
// margins. The negative controls are the jacobian_transpose runs of the same tasks
// (tests/configs/pipeline_outcome_test.cpp: pre-tension det F 1.874, liver 1.990).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace softafford {
namespace {

struct Outcome {
  test::CliResult cli;
  YAML::Node summary;
  std::vector<double> world_strain;  // log.csv max_strain, one per step
};

std::vector<double> column(const std::string& csv_path, const std::string& name) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return {};
  const auto index = static_cast<std::size_t>(it - header.begin());
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t k = 0; k <= index && std::getline(ls, cell, ','); ++k) {
    }
    values.push_back(std::stod(cell));
  }
  return values;
}

Outcome runToTheEnd(const std::string& config, const std::vector<std::string>& sets = {}) {
  Outcome r;
  const std::string dir = test::freshDir("mpc_outcome");
  std::vector<std::string> args = {"run", std::string(PROJECT_CONFIG_DIR) + "/" + config, "--out",
                                   dir};
  for (const std::string& set : sets) {
    args.push_back("--set");
    args.push_back(set);
  }
  r.cli = test::runCli(args, 900);
  r.summary = test::readJson(dir + "/summary.json");
  r.world_strain = column(dir + "/log.csv", "max_strain");
  std::printf("%s\n", r.cli.out.c_str());
  return r;
}

/// max_i |true_final_kappa_i - target_i|
double trueFeatureError(const Outcome& r) {
  const YAML::Node truth = r.summary["true_final_kappa"], target = r.summary["target_kappa"];
  double worst = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    worst = std::max(worst, std::abs(truth[i].as<double>() - target[i].as<double>()));
  return worst;
}

double largest(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end());
}

void print(const char* name, const Outcome& r) {
  std::printf("%s: %d steps, true feature error %.3e, world max strain %.4f (summary %.4f)\n", name,
              r.summary["steps"].as<int>(), trueFeatureError(r), largest(r.world_strain),
              r.summary["max_strain"].as<double>());
}

// Experiment 1: converges; the strain limit is enforced on the model (the plant's det F is
// higher, see the pipeline's notes).
TEST(MpcPretension, ConvergesWithinATenthOfAMillimetre) {
  const Outcome r = runToTheEnd("paper/pretension_mpc.yaml");
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  print("pretension_mpc", r);
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = r.summary["steps"].as<int>();
  EXPECT_GE(steps, 220);  // measured 251 (jacobian_transpose: 387)
  EXPECT_LE(steps, 290);
  EXPECT_LT(trueFeatureError(r), 1e-4);  // measured 4.0e-5 m
  ASSERT_EQ(r.world_strain.size(), static_cast<std::size_t>(steps));
  EXPECT_NEAR(largest(r.world_strain), 1.772, 0.03);  // measured 1.7722
}

// Experiment 2 (Fig. 8): with the margin that makes the model's bound hold on the plant, the
// {55, 98} pre-tension stops short with the world's det F at the limit.
TEST(MpcStrainLimit, Contacts55And98StopShortAtTheLimit) {
  const Outcome r = runToTheEnd("paper/strain_limit_55_98_mpc.yaml");
  ASSERT_EQ(r.cli.status, 1) << r.cli.err;  // not achieved (max_steps)
  print("strain_limit_55_98_mpc", r);
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "max_steps");
  ASSERT_EQ(r.world_strain.size(), 400u);
  // The world's det F never above 1.4, and at the limit: measured 1.3746.
  EXPECT_LE(largest(r.world_strain), 1.4);
  EXPECT_GE(largest(r.world_strain), 1.35);
  // Stopped short: the stop bound is 1e-4 m; measured true errors 0.46, 1.01, 0.94 mm.
  EXPECT_GT(trueFeatureError(r), 5e-4);
  // Not a weak controller: the loss fell to a fifth (measured 1.00e-5 -> 2.03e-6) and no
  // step ever crossed the limit.
  EXPECT_LT(r.summary["final_loss"].as<double>(), 0.3 * r.summary["initial_loss"].as<double>());
}

TEST(MpcStrainLimit, Contacts77And118ConvergeUnderTheLimit) {
  const Outcome r = runToTheEnd("paper/strain_limit_77_118_mpc.yaml");
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  print("strain_limit_77_118_mpc", r);
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = r.summary["steps"].as<int>();
  EXPECT_GE(steps, 50);  // measured 59
  EXPECT_LE(steps, 75);
  EXPECT_LT(trueFeatureError(r), 3e-5);  // measured 9.5e-6 m; bound 3e-5
  EXPECT_LE(largest(r.world_strain), 1.4);
  EXPECT_NEAR(largest(r.world_strain), 1.221, 0.03);  // measured 1.2209
}

// Experiment 3 (Fig. 10): cosine 0.78 at marker 30 with both legs kept.
TEST(MpcAngle, ReachesTheCosineWithTheLegsKept) {
  const Outcome r = runToTheEnd("paper/angle_mpc.yaml");
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  print("angle_mpc", r);
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = r.summary["steps"].as<int>();
  EXPECT_GE(steps, 55);  // measured 67
  EXPECT_LE(steps, 85);
  const YAML::Node truth = r.summary["true_final_kappa"], target = r.summary["target_kappa"];
  std::printf("angle_mpc true errors: cosine %.3e, legs %.3e %.3e m\n",
              std::abs(truth[0].as<double>() - 0.78),
              std::abs(truth[1].as<double>() - target[1].as<double>()),
              std::abs(truth[2].as<double>() - target[2].as<double>()));
  // Measured true errors: cosine 2.63e-4, legs 4.6e-6 and 1.61e-5 m; bounds 6e-4, 1.2e-5 and
  // 4e-5 (about 2.5 x).
  EXPECT_LT(std::abs(truth[0].as<double>() - 0.78), 6e-4);
  EXPECT_LT(std::abs(truth[1].as<double>() - target[1].as<double>()), 1.2e-5);
  EXPECT_LT(std::abs(truth[2].as<double>() - target[2].as<double>()), 4e-5);
  EXPECT_NEAR(largest(r.world_strain), 1.347, 0.03);  // measured 1.3469, limit 1.4
}

// Experiment 5 (Fig. 9): under det F <= 1.4 the liver's world strain never crosses the
// limit (jacobian_transpose: 1.99, tests/configs/pipeline_outcome_test.cpp), but the limit,
// measured on the model, stops the retraction 4 cm short (the paper reached 1 mm). The target
// is not reachable under the plant's det F <= 1.4 with one tool node (its state at the target
// is unique and has det F 1.99; along jacobian_transpose's path det F passes 1.4 at 40.1 mm
// from the target): see the pipeline's notes. About 100 s on this host.
TEST(MpcLiver, WorldStrainStaysUnderTheLimitButTheTargetIsNotReached) {
  const Outcome r = runToTheEnd("liver/liver_retraction_mpc.yaml");
  ASSERT_EQ(r.cli.status, 1) << r.cli.err;  // not achieved within max_steps
  print("liver_retraction_mpc", r);
  ASSERT_EQ(r.world_strain.size(), 100u);
  EXPECT_LE(largest(r.world_strain), 1.4);  // measured 1.3790
  EXPECT_NEAR(largest(r.world_strain), 1.379, 0.015);
  const double rmse = r.summary["true_marker_rmse_m"].as<double>();
  EXPECT_NEAR(rmse, 0.0424, 0.004);  // measured 42.4 mm
  // Progress until the limit: loss 2.65e-3 -> 9.0e-4 (measured).
  EXPECT_LT(r.summary["final_loss"].as<double>(), 0.4 * r.summary["initial_loss"].as<double>());
}

/// The plant's true loss at the end, 1/2 |true_final_kappa - target|^2 (the multi-point
/// feature's unit weights), over the initial loss.
double trueLossRatio(const Outcome& r) {
  const YAML::Node truth = r.summary["true_final_kappa"], target = r.summary["target_kappa"];
  double loss = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double e = truth[i].as<double>() - target[i].as<double>();
    loss += 0.5 * e * e;
  }
  return loss / r.summary["initial_loss"].as<double>();
}

// Experiment 6 (Fig. 11): the sheet as a surface with bending under gravity, four edge markers
// to 3D targets (the plant's response to a known displacement of both contacts, 1 cm out of
// the plane): the loss reduced by >= 99 % with the world's det F under the limit of 1.4.
TEST(MpcSurfaceBending, ReducesTheLossByMoreThan99PercentUnderTheLimit) {
  const Outcome r = runToTheEnd("paper/surface_bending_mpc.yaml");
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  print("surface_bending_mpc", r);
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "feature_error_below");
  const int steps = r.summary["steps"].as<int>();
  EXPECT_GE(steps, 55);  // measured 65
  EXPECT_LE(steps, 80);
  std::printf("surface_bending_mpc: loss ratio %.3e, true loss ratio %.3e, true RMSE %.3e m\n",
              r.summary["final_loss"].as<double>() / r.summary["initial_loss"].as<double>(),
              trueLossRatio(r), r.summary["true_marker_rmse_m"].as<double>());
  // Loss 7.11e-5 -> 9.0e-10 m^2 (measured ratio 1.27e-5, bound 3e-5); the plant's true loss
  // too (measured ratio 5.17e-6, true RMSE 13.6 um; bound 1.5e-5).
  EXPECT_NEAR(r.summary["initial_loss"].as<double>(), 7.105e-5, 1e-7);
  EXPECT_LT(r.summary["final_loss"].as<double>(), 3e-5 * r.summary["initial_loss"].as<double>());
  EXPECT_LT(trueLossRatio(r), 1.5e-5);
  EXPECT_LT(r.summary["true_marker_rmse_m"].as<double>(), 3e-5);
  ASSERT_EQ(r.world_strain.size(), static_cast<std::size_t>(steps));
  EXPECT_LE(largest(r.world_strain), 1.4);
  EXPECT_NEAR(largest(r.world_strain), 1.353, 0.02);  // measured 1.3533 (the model's 1.237)
}

// Negative control: without bending the model's membrane carries no weight out of its plane,
// and its settled state does not exist (Newton does not converge): a configuration error at
// `contacts:`, exit status 2, not a run on a meaningless model.
TEST(MpcSurfaceBending, WithoutBendingTheModelCannotSettle) {
  const std::string dir = test::freshDir("mpc_outcome");
  const test::CliResult cli =
      test::runCli({"run", std::string(PROJECT_CONFIG_DIR) + "/paper/surface_bending_mpc.yaml",
                    "--set", "model.bending.enabled=false", "--out", dir},
                   300);
  EXPECT_EQ(cli.status, 2) << cli.err;
  EXPECT_NE(cli.err.find("error: contacts (pipeline): pd: settle: the static equilibrium under "
                         "gravity did not converge"),
            std::string::npos)
      << cli.err;
}

// The same task under the adaptive baseline (`--set controller.use=adaptive`): it converges
// too, more slowly (measured 80 steps, loss 4.5e-9, world det F 1.347, tracking error 9.0e-5
// vs MPC's 8.8e-5 m); it ignores the strain limit, which this target does not reach.
TEST(MpcSurfaceBending, TheAdaptiveBaselineConvergesMoreSlowly) {
  const Outcome r = runToTheEnd("paper/surface_bending_mpc.yaml", {"controller.use=adaptive"});
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  print("surface_bending_adaptive", r);
  EXPECT_EQ(r.summary["choices"]["controller"].as<std::string>(), "adaptive");
  const int steps = r.summary["steps"].as<int>();
  EXPECT_GE(steps, 70);  // measured 80
  EXPECT_LE(steps, 100);
  EXPECT_LT(trueLossRatio(r), 1e-4);  // measured 99.994 % reduction (summary's loss)
  EXPECT_NEAR(largest(r.world_strain), 1.347, 0.02);  // measured 1.3474
}

}  // namespace
}  // namespace softafford
