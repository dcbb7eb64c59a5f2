// `softafford compare`: its table and JSON against the runs' own summary.json (real short runs
// of the shipped pre-tension pipeline), Welch's test through the CLI on hand-written runs with
// a hand-computed answer, and every bad input with its message and exit status 2.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli_runner.hpp"
#include "run_directories.hpp"

namespace softafford::test {
namespace {

// Two-sided tail of Student's t with df degrees of freedom (any real df > 0): 1 minus Simpson's
// integral of the density over [-|t|, |t|].
double referenceTwoSidedP(double t, double df) {
  const double c = std::exp(std::lgamma((df + 1) / 2) - std::lgamma(df / 2)) / std::sqrt(df * M_PI);
  const auto density = [&](double x) { return c * std::pow(1 + x * x / df, -(df + 1) / 2); };
  const int n = 20000;
  const double h = std::abs(t) / n;
  double sum = density(0.0) + density(std::abs(t));
  for (int k = 1; k < n; ++k) sum += density(k * h) * (k % 2 ? 4 : 2);
  return 1.0 - 2.0 * sum * h / 3.0;
}

class CompareRealRuns : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    for (int seed : {1, 2, 3, 4}) {
      runs_.push_back(shortPretensionRun(seed, 15, error));
      if (runs_.back().empty()) setup_error_ = error;
    }
  }
  void SetUp() override { ASSERT_TRUE(setup_error_.empty()) << setup_error_; }
  static inline std::vector<std::string> runs_;
  static inline std::string setup_error_;
};

TEST_F(CompareRealRuns, TableAndJsonCarryTheSummaryFigures) {
  const CliResult text = runCli({"compare", runs_[0], runs_[1]});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("jacobian_transpose"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("no (max_steps)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(runs_[1]), std::string::npos) << text.out;

  const CliResult json = runCli({"compare", runs_[0], runs_[1], "--json"});
  ASSERT_EQ(json.status, 0) << json.err;
  const YAML::Node out = YAML::Load(json.out);
  ASSERT_EQ(out["runs"].size(), 2u);
  EXPECT_FALSE(out["welch"]) << "no groups, no test";
  for (int i = 0; i < 2; ++i) {
    const YAML::Node run = out["runs"][i];
    const YAML::Node summary = readJson(runs_[i] + "/summary.json");
    EXPECT_EQ(run["dir"].as<std::string>(), runs_[i]);
    EXPECT_EQ(run["controller"].as<std::string>(), "jacobian_transpose");
    EXPECT_FALSE(run["converged"].as<bool>());
    EXPECT_EQ(run["stop_reason"].as<std::string>(), "max_steps");
    EXPECT_EQ(run["steps"].as<int>(), 15);
    EXPECT_EQ(run["steps"].as<int>(), summary["steps"].as<int>());
    // The JSON writer keeps 10 significant digits.
    EXPECT_NEAR(run["final_loss"].as<double>(), summary["final_loss"].as<double>(),
                1e-9 * summary["final_loss"].as<double>());
    EXPECT_NEAR(run["max_strain"].as<double>(), summary["max_strain"].as<double>(), 1e-9);
    EXPECT_GT(run["max_strain"].as<double>(), 1.0);  // the sheet is stretched (about 1.05)
    EXPECT_NEAR(run["control_ms_mean"].as<double>(),
                summary["timing_ms"]["control"]["mean"].as<double>(), 1e-9);
    EXPECT_EQ(run["strain_measure"].as<std::string>(), "area_ratio");
    EXPECT_TRUE(run["strain_limit"].IsNull());  // pretension_jt has no strain limit
    // Whether tracking_error_mean is there depends on the core's run loop: compare passes
    // summary.json's value through, or null.
    if (summary["tracking_error_mean"])
      EXPECT_NEAR(run["tracking_error_mean"].as<double>(),
                  summary["tracking_error_mean"].as<double>(), 1e-9);
    else
      EXPECT_TRUE(run["tracking_error_mean"].IsNull());
  }
}

TEST_F(CompareRealRuns, WelchBetweenGroupsOfRealRuns) {
  const CliResult r = runCli({"compare", runs_[0], runs_[1], "--vs", runs_[2], runs_[3], "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const YAML::Node out = YAML::Load(r.out);
  EXPECT_EQ(out["groups"]["A"]["runs"].size(), 2u);
  EXPECT_EQ(out["groups"]["B"]["runs"][1].as<std::string>(), runs_[3]);
  EXPECT_EQ(out["runs"][2]["group"].as<std::string>(), "B");
  // final_loss recomputed here from the four summaries: t and df by Welch's formulas.
  std::vector<double> loss;
  for (const auto& dir : runs_)
    loss.push_back(readJson(dir + "/summary.json")["final_loss"].as<double>());
  const double ma = (loss[0] + loss[1]) / 2, mb = (loss[2] + loss[3]) / 2;
  const double va = (std::pow(loss[0] - ma, 2) + std::pow(loss[1] - ma, 2)) / 1 / 2;
  const double vb = (std::pow(loss[2] - mb, 2) + std::pow(loss[3] - mb, 2)) / 1 / 2;
  const YAML::Node w = out["welch"]["final_loss"];
  EXPECT_NEAR(w["mean_a"].as<double>(), ma, 1e-9 * ma);
  EXPECT_NEAR(w["mean_b"].as<double>(), mb, 1e-9 * mb);
  EXPECT_NEAR(w["t"].as<double>(), (ma - mb) / std::sqrt(va + vb), 1e-6);
  EXPECT_NEAR(w["df"].as<double>(), std::pow(va + vb, 2) / (va * va + vb * vb), 1e-6);
  // p against the two-sided tail of Student's t integrated here (Simpson, independent of the
  // core's incomplete beta) at the t and df just computed; printed, bound 1e-9 absolute.
  const double t = (ma - mb) / std::sqrt(va + vb);
  const double df = std::pow(va + vb, 2) / (va * va + vb * vb);
  const double p = w["p"].as<double>();
  std::printf("welch final_loss: t %.6g, df %.6g, p %.6g (reference %.6g)\n", t, df, p,
              referenceTwoSidedP(t, df));
  EXPECT_NEAR(p, referenceTwoSidedP(t, df), 1e-9);
  EXPECT_EQ(out["welch"]["steps"]["note"].as<std::string>(),
            "both groups have zero variance: the test is undefined");  // 15 steps each
  EXPECT_TRUE(out["welch"]["steps"]["p"].IsNull());
}

// The hand-computed example of welch_test_test.cpp through the CLI: tracking errors
// A = {20, 22, 19, 21, 23}, B = {25, 27, 24, 26, 30, 28} (x 1e-5, in m):
// t = -5.013026509266504, df = 8.898233809924305, p = 7.513998196178899e-4 (scipy).
TEST(CompareWrittenRuns, WelchOnTrackingErrorMatchesTheHandComputedExample) {
  std::vector<std::string> args = {"compare"};
  int i = 0;
  for (double e : {20, 22, 19, 21, 23})
    args.push_back(writtenRun("mpc" + std::to_string(i++), "mpc", e * 1e-5));
  args.push_back("--vs");
  for (double e : {25, 27, 24, 26, 30, 28})
    args.push_back(writtenRun("adaptive" + std::to_string(i++), "adaptive", e * 1e-5));
  args.push_back("--json");
  const CliResult r = runCli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const YAML::Node w = YAML::Load(r.out)["welch"]["tracking_error_mean"];
  EXPECT_EQ(w["n_a"].as<int>(), 5);
  EXPECT_EQ(w["n_b"].as<int>(), 6);
  EXPECT_NEAR(w["mean_a"].as<double>(), 21e-5, 1e-14);
  EXPECT_NEAR(w["t"].as<double>(), -5.013026509266504, 1e-8);  // 10 digits in the JSON
  EXPECT_NEAR(w["df"].as<double>(), 8.898233809924305, 1e-8);
  EXPECT_NEAR(w["p"].as<double>(), 7.513998196178899e-4, 1e-12);
  EXPECT_LT(w["p"].as<double>(), 1e-3);
  EXPECT_EQ(YAML::Load(r.out)["groups"]["A"]["controllers"].as<std::string>(), "mpc");

  args.pop_back();  // the text table
  const CliResult text = runCli(args);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("tracking_error_mean"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("-5.013"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("0.000751"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("A (5 runs: mpc) vs B (6 runs: adaptive)"), std::string::npos)
      << text.out;
}

TEST(CompareWrittenRuns, ARunWithoutTrackingErrorShowsADashAndIsNotTested) {
  const std::string a1 = writtenRun("a1", "mpc", 1e-5), a2 = writtenRun("a2", "mpc", 2e-5);
  const std::string b1 = writtenRun("b1", "jacobian_transpose", std::nullopt);
  const std::string b2 = writtenRun("b2", "jacobian_transpose", std::nullopt);
  const CliResult r = runCli({"compare", a1, a2, "--vs", b1, b2, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const YAML::Node out = YAML::Load(r.out);
  EXPECT_TRUE(out["runs"][2]["tracking_error_mean"].IsNull());
  EXPECT_EQ(out["runs"][0]["tracking_error_steps"].as<int>(), 49);
  EXPECT_NEAR(out["runs"][0]["strain_limit"].as<double>(), 1.4, 1e-12);
  EXPECT_EQ(out["welch"]["tracking_error_mean"]["missing_in"].as<std::string>(), b1);
  const CliResult text = runCli({"compare", a1, b1});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("1e-05"), std::string::npos) << text.out;
  // b1's row ends with its tracking error "-" and control ms 0.5.
  EXPECT_NE(text.out.find("-         0.5\n"), std::string::npos) << text.out;
}

struct BadInput {
  int status;
  std::string err;
};

BadInput compare(const std::vector<std::string>& args) {
  std::vector<std::string> full = {"compare"};
  full.insert(full.end(), args.begin(), args.end());
  const CliResult r = runCli(full);
  return {r.status, r.err};
}

TEST(CompareErrors, MissingDirectoryAndSummary) {
  const std::string good = writtenRun("good", "mpc", 1e-5);
  const std::string missing = freshDir("gone") + "/nothing";
  BadInput r = compare({good, missing});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(missing + ": error: expected a run directory (the --out DIR of "
                                 "`softafford run`): not found"),
            std::string::npos)
      << r.err;
  const std::string empty = freshDir("empty");
  r = compare({empty});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(empty + "/summary.json: error: expected summary.json in the run directory"),
            std::string::npos)
      << r.err;
  // Both bad directories are listed, not only the first.
  r = compare({missing, empty});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("2 configuration errors"), std::string::npos) << r.err;
}

TEST(CompareErrors, MalformedOrIncompleteSummary) {
  const std::string dir = writtenRun("broken", "mpc", 1e-5);
  writeFile(dir + "/summary.json", "{\n  \"name\": \"x\",\n  \"steps\": [1, 2\n}\n");
  BadInput r = compare({dir});
  EXPECT_EQ(r.status, 2);
  // Located at the line and column yaml-cpp stopped at.
  EXPECT_NE(r.err.find(dir + "/summary.json:4:1: error: invalid YAML"), std::string::npos) << r.err;

  writeFile(dir + "/summary.json",
            "{\"name\": \"x\", \"converged\": true, \"stop_reason\": \"max_steps\","
            " \"final_loss\": 1.0}\n");
  r = compare({dir});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "/summary.json:1:1: error: expected key 'steps' (an integer)"),
            std::string::npos)
      << r.err;

  writeFile(dir + "/summary.json",
            "{\"name\": \"x\", \"converged\": true, \"stop_reason\": \"max_steps\","
            " \"steps\": 3, \"final_loss\": \"low\"}\n");
  r = compare({dir});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.err.find(dir + "/summary.json:1:88: error: final_loss: expected a number, got \"low\""),
      std::string::npos)
      << r.err;

  writeFile(dir + "/summary.json", "[1, 2]\n");
  r = compare({dir});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "/summary.json"), std::string::npos) << r.err;
}

TEST(CompareErrors, GroupsNeedTwoRunsEach) {
  const std::string a = writtenRun("a", "mpc", 1e-5), b = writtenRun("b", "mpc", 2e-5);
  const std::string c = writtenRun("c", "adaptive", 3e-5);
  BadInput r = compare({a, b, "--vs", c});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("group B has 1 run(s): Welch's t-test needs at least 2 runs in each group"),
            std::string::npos)
      << r.err;
  r = compare({a, "--vs", b, c});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("group A has 1 run(s)"), std::string::npos) << r.err;
  r = compare({a, b, "--vs"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing the RUN_DIRs of group B after --vs"), std::string::npos) << r.err;
  r = compare({a, "--vs", b, "--vs", c});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--vs given twice"), std::string::npos) << r.err;
}

TEST(CompareErrors, UsageErrors) {
  BadInput r = compare({});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("softafford: missing RUN_DIR"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("usage: softafford compare"), std::string::npos) << r.err;
  r = compare({"--csv", "x"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown option '--csv'"), std::string::npos) << r.err;
  const CliResult help = runCli({"compare", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--vs RUN_DIR..."), std::string::npos) << help.out;
}

}  // namespace
}  // namespace softafford::test
