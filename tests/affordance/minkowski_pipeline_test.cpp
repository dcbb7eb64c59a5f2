// The shipped Minkowski affordance pipelines (configs/paper/affordance_*.yaml) end to end with
// the real `minkowski` metric (the other affordance tests score with test_affordance, which
// reads only a radius): the ranking's best pair of each, and the validation sweep of Fig. 12
// on a reduced candidate set of affordance_83_93.yaml (the shipped file with its candidates
// replaced, everything else as shipped), its Spearman rho and p recomputed from sweep.csv and
// near the measured values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "sweep_statistics.hpp"
#include "sweep_table.hpp"

namespace softafford {
namespace {

std::string shipped(const std::string& name) {
  return std::string(PROJECT_CONFIG_DIR) + "/paper/" + name;
}

struct Ranking {
  std::string best;
  double best_affordance = 0.0;
  int scored = 0;
};

Ranking rank(const std::string& config) {
  const std::string dir = test::freshDir("minkowski-ranking");
  const test::CliResult r = test::runCli({"affordance", config, "--out", dir}, 300);
  EXPECT_EQ(r.status, 0) << r.err;
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  Ranking out;
  out.best = summary["best"]["contacts"][0].as<std::string>() + " " +
             summary["best"]["contacts"][1].as<std::string>();
  out.best_affordance = summary["best"]["affordance"].as<double>();
  out.scored = summary["scored"].as<int>();
  std::printf("%s: best %s, affordance %.6e, %d scored\n", config.c_str(), out.best.c_str(),
              out.best_affordance, out.scored);
  return out;
}

// The best pair of each shipped pipeline under the minkowski metric (superposition, the
// shipped setting), 325 pairs each. Measured: 83/93 113 115 with 5.51729e-7 (the pair of
// docs/affordance.md), 92/104 115 117 with 5.71417e-7, 103/104 66 116 with 1.12456e-7;
// bound 1e-4 relative (the support functions are exact, the model solve iterative).
TEST(MinkowskiPipelines, TheRankingsBestPairs) {
  const Ranking r83 = rank(shipped("affordance_83_93.yaml"));
  EXPECT_EQ(r83.scored, 325);
  EXPECT_EQ(r83.best, "113 115");
  EXPECT_NEAR(r83.best_affordance, 5.51729e-7, 1e-4 * 5.51729e-7);
  const Ranking r92 = rank(shipped("affordance_92_104.yaml"));
  EXPECT_EQ(r92.scored, 325);
  EXPECT_EQ(r92.best, "115 117");
  EXPECT_NEAR(r92.best_affordance, 5.71417e-7, 1e-4 * 5.71417e-7);
  const Ranking r103 = rank(shipped("affordance_103_104.yaml"));
  EXPECT_EQ(r103.scored, 325);
  EXPECT_EQ(r103.best, "66 116");
  EXPECT_NEAR(r103.best_affordance, 1.12456e-7, 1e-4 * 1.12456e-7);
}

/// Average ranks (ties share theirs), for Spearman's rho as the Pearson correlation of ranks.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    double below = 0, equal = 0;
    for (double w : v) below += w < v[i], equal += w == v[i];
    r[i] = below + (equal + 1) / 2;
  }
  return r;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

/// affordance_83_93.yaml with its 27 candidates replaced by `candidates` (YAML list items).
std::string reducedConfig(const std::string& candidates) {
  std::string text = test::readFile(shipped("affordance_83_93.yaml"));
  const std::size_t at = text.find("  candidates:\n");
  EXPECT_NE(at, std::string::npos);
  text = text.substr(0, at) + "  candidates:\n" + candidates;
  const std::string path = test::freshDir("minkowski-reduced") + "/affordance_83_93_reduced.yaml";
  test::writeFile(path, text);
  return path;
}

// Fig. 12 on nine of the 27 candidates (three per edge, 34 pairs 0.02 m apart), the shipped
// pipeline otherwise: the better the minkowski affordance, the less the tissue is strained at
// the end. Measured (seed 1): 27 of 34 converged, rho -0.651, p 2.4e-4 (the full sweep:
// rho -0.692, p 4.1e-35 over 237, docs/affordance.md); 32 s with 2 jobs on a loaded 2-core
// machine. Bounds: rho within 0.05 of the measured, p below 1e-3, 24-30 converged.
TEST(MinkowskiPipelines, ReducedSweepOf83And93ConfirmsTheRanking) {
  const std::string config = reducedConfig(
      "    - {nodes: [33, 66, 99], action_set: half_ball, inward_radius: 5.0e-5}\n"
      "    - {nodes: [43, 76, 109], action_set: half_ball, inward_radius: 5.0e-5}\n"
      "    - {nodes: [111, 115, 119], action_set: half_ball, inward_radius: 5.0e-5}\n");
  const std::string dir = test::freshDir("minkowski-sweep");
  const test::CliResult r = test::runCli({"sweep", config, "--out", dir, "--jobs", "2"}, 600);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<core::SweepRow> rows = core::readSweepTable(dir + "/sweep.csv");
  ASSERT_EQ(rows.size(), 34u);  // C(9, 2) = 36 less the two corner pairs 0.014 m apart
  std::vector<double> affordance, strain;
  for (const core::SweepRow& row : rows) {
    if (!row.converged || !row.final_total_strain) continue;
    affordance.push_back(row.affordance);
    strain.push_back(*row.final_total_strain);
  }
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  const double rho = summary["spearman_rho"].as<double>(), p = summary["spearman_p"].as<double>();
  const double reference = pearson(ranks(affordance), ranks(strain));
  std::printf("reduced sweep: %zu of %zu converged, rho %.4f (reference %.4f), p %.3g\n",
              affordance.size(), rows.size(), rho, reference, p);
  EXPECT_EQ(summary["n"].as<int>(), static_cast<int>(affordance.size()));
  EXPECT_GE(affordance.size(), 24u);
  EXPECT_LE(affordance.size(), 30u);
  EXPECT_NEAR(rho, reference, 1e-9);
  EXPECT_NEAR(rho, -0.651, 0.05);
  EXPECT_LT(p, 1e-3);
}

}  // namespace
}  // namespace softafford
