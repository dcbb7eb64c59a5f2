// The validation sweep: its statistics against independent reference computations, the
// action-set projection of the safety filter, and `softafford sweep` on a small subset
// (outcome, statistics recomputed from its table, resume).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "action_set_projection.hpp"
#include "cli_runner.hpp"
#include "safety_filter.hpp"
#include "sweep_statistics.hpp"
#include "sweep_table.hpp"

namespace softafford {
namespace {

// Two-sided tail of Student's t by Simpson integration of its density (reference for the
// core's incomplete-beta route).
double referenceTwoSidedP(double t, double df) {
  const double c = std::exp(std::lgamma((df + 1) / 2) - std::lgamma(df / 2)) / std::sqrt(df * M_PI);
  auto density = [&](double x) { return c * std::pow(1 + x * x / df, -(df + 1) / 2); };
  const double a = 0.0, b = std::abs(t);
  const int n = 20000;
  const double h = (b - a) / n;
  double sum = density(a) + density(b);
  for (int k = 1; k < n; ++k) sum += density(a + k * h) * (k % 2 ? 4 : 2);
  return 1.0 - 2.0 * sum * h / 3.0;
}

// Spearman's rho for data without ties: 1 - 6 sum d^2 / (n (n^2 - 1)).
double referenceRho(const std::vector<double>& x, const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  double d2 = 0;
  for (int i = 0; i < n; ++i) {
    int rx = 1, ry = 1;
    for (int j = 0; j < n; ++j) rx += x[j] < x[i], ry += y[j] < y[i];
    d2 += (rx - ry) * (rx - ry);
  }
  return 1.0 - 6.0 * d2 / (n * (n * n - 1.0));
}

TEST(SweepStatistics, AverageRanksShareTies) {
  EXPECT_EQ(core::averageRanks({3, 1, 4, 1, 5}), (std::vector<double>{3, 1.5, 4, 1.5, 5}));
}

TEST(SweepStatistics, SpearmanAndPAgainstReferences) {
  const std::vector<double> x = {0.3, 1.2, 0.7, 2.5, 1.9, 0.1, 3.3, 2.2, 0.9, 1.4};
  const std::vector<double> y = {5.0, 2.1, 4.4, 1.0, 2.6, 3.9, 0.7, 1.1, 2.0, 3.0};
  const core::SweepStatistics s = core::sweepStatistics(x, y);
  EXPECT_EQ(s.n, 10);
  EXPECT_NEAR(s.spearman_rho, referenceRho(x, y), 1e-12);  // d^2 = 306
  EXPECT_NEAR(s.spearman_rho, -47.0 / 55.0, 1e-12);
  const double t = s.spearman_rho * std::sqrt(8.0 / (1 - s.spearman_rho * s.spearman_rho));
  EXPECT_NEAR(s.spearman_p, referenceTwoSidedP(t, 8.0), 1e-9);  // 0.00163
  // Negative controls: y negated reverses every rank, so rho is +47/55 and p the same; y
  // reversed in order is another pairing, d^2 = 198: rho = 1 - 6 * 198 / 990 = -1/5.
  std::vector<double> negated;
  for (double v : y) negated.push_back(-v);
  const core::SweepStatistics flipped = core::sweepStatistics(x, negated);
  EXPECT_NEAR(flipped.spearman_rho, 47.0 / 55.0, 1e-12);
  EXPECT_NEAR(flipped.spearman_p, s.spearman_p, 1e-12);
  std::vector<double> reversed(y.rbegin(), y.rend());
  EXPECT_NEAR(core::sweepStatistics(x, reversed).spearman_rho, -0.2, 1e-12);
  EXPECT_NEAR(referenceRho(x, reversed), -0.2, 1e-12);
}

TEST(SweepStatistics, ReciprocalFitRecoversItsCoefficients) {
  std::vector<double> x, y;
  for (int k = 1; k <= 8; ++k) x.push_back(0.5 * k), y.push_back(2.0 / (0.5 * k) + 3.0);
  const core::SweepStatistics s = core::sweepStatistics(x, y);
  EXPECT_NEAR(s.fit_a, 2.0, 1e-12);
  EXPECT_NEAR(s.fit_b, 3.0, 1e-12);
  EXPECT_LT(s.fit_rmse, 1e-12);
  y[3] += 0.8;  // one residual: rmse = 0.8 sqrt(1/8 ... ) > 0.1
  EXPECT_GT(core::sweepStatistics(x, y).fit_rmse, 0.1);
}

ActionSet leftHalfBall() {
  ActionSet set;
  set.radius = 2e-4;
  set.inward_radius = 5e-5;
  set.halfspace_normals = {Vector::Unit(2, 0)};  // outward is -x: n = +x, n.u <= 0
  return set;
}

TEST(ActionSetProjection, NearestPointOfAHalfBallWithAnInwardBall) {
  const ActionSet set = leftHalfBall();
  auto project = [&](double x, double y) {
    Vector u(2);
    u << x, y;
    return core::projectOntoActionSet(set, u);
  };
  // Outward, too long: clamped to the radius.
  EXPECT_TRUE(project(-3e-4, 0).isApprox(Vector::Unit(2, 0) * -2e-4));
  // Inward and tangential: the inward ball (distance 9.1e-5) is nearer than the plane (1e-4).
  const Vector a = project(1e-4, 1e-4);
  EXPECT_NEAR(a(0), 5e-5 * M_SQRT1_2, 1e-15);
  EXPECT_NEAR(a(1), 5e-5 * M_SQRT1_2, 1e-15);
  // Mostly tangential: the plane is nearer (distance 2e-5 < 1.5e-4 - 5e-5).
  const Vector b = project(2e-5, 1.5e-4);
  EXPECT_NEAR(b(0), 0.0, 1e-15);
  EXPECT_NEAR(b(1), 1.5e-4, 1e-15);
  // Inside: unchanged.
  EXPECT_TRUE(project(3e-5, -2e-5).isApprox((Vector(2) << 3e-5, -2e-5).finished()));
}

TEST(ActionSetProjection, TheSafetyFilterEnforcesAndCountsIt) {
  core::SafetyFilter filter(2, 2, 2e-4, {leftHalfBall(), ActionSet{2e-4, {}, {}, 0.0}});
  Vector action(4);
  action << 1e-4, 1e-4, 1e-4, 1e-4;  // contact 0 inward: projected; contact 1 a ball: kept
  const core::SafetyVerdict v = filter.apply(action);
  EXPECT_TRUE(v.ok);
  EXPECT_EQ(v.clamped_contacts, 1);
  EXPECT_NEAR(action(0), 5e-5 * M_SQRT1_2, 1e-15);
  EXPECT_DOUBLE_EQ(action(2), 1e-4);
}

// `softafford sweep` on sweep_subset.yaml: 15 pairs of 6 candidates, mpc with their half-planes.
TEST(SweepCli, SubsetRunsEveryPairAndItsStatisticsMatchItsTable) {
  const std::string dir = test::freshDir("sweep");
  const std::string config = std::string(AFFORDANCE_CONFIG_DIR) + "/sweep_subset.yaml";
  const std::vector<std::string> args = {"sweep",  config, "--out",         dir,
                                         "--jobs", "2",    "--plugin-path", TEST_PLUGIN_DIR};
  const test::CliResult r = test::runCli(args, 600);
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<core::SweepRow> rows = core::readSweepTable(dir + "/sweep.csv");
  ASSERT_EQ(rows.size(), 15u);
  std::vector<double> affordance, strain;
  int converged = 0;
  for (const core::SweepRow& row : rows) {
    ASSERT_TRUE(row.final_total_strain) << row.contacts;
    EXPECT_GT(*row.final_total_strain, 0.0);  // every run stretched the tissue
    EXPECT_LE(row.steps, 400);
    if (!row.converged) {
      EXPECT_EQ(row.steps, 400) << row.contacts;  // not converged: the step limit
      continue;
    }
    ++converged;
    affordance.push_back(row.affordance);
    strain.push_back(*row.final_total_strain);
  }
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  EXPECT_EQ(summary["runs"].as<int>(), 15);
  EXPECT_EQ(summary["converged"].as<int>(), converged);
  EXPECT_EQ(summary["n"].as<int>(), converged);
  // Measured: 10 converged, rho -0.709, p 0.022 (the test metric, not minkowski).
  EXPECT_GE(converged, 8);
  EXPECT_LE(converged, 12);
  EXPECT_NEAR(summary["spearman_rho"].as<double>(), referenceRho(affordance, strain), 1e-9);
  EXPECT_LT(summary["spearman_rho"].as<double>(), -0.4);
  const double rho = summary["spearman_rho"].as<double>();
  const double t = rho * std::sqrt((converged - 2) / (1 - rho * rho));
  EXPECT_NEAR(summary["spearman_p"].as<double>(), referenceTwoSidedP(t, converged - 2), 1e-8);

  // Resume: drop the last 5 rows; the sweep runs only those again and ends with the same.
  {
    std::ifstream in(dir + "/sweep.csv");
    std::string text, line;
    for (int k = 0; k < 11 && std::getline(in, line); ++k) text += line + "\n";
    in.close();
    test::writeFile(dir + "/sweep.csv", text);
  }
  const test::CliResult again = test::runCli(args, 600);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("15 combinations, 10 done, 5 to run"), std::string::npos) << again.out;
  EXPECT_EQ(core::readSweepTable(dir + "/sweep.csv").size(), 15u);
  EXPECT_NEAR(test::readJson(dir + "/summary.json")["spearman_rho"].as<double>(), rho, 1e-12);

  // `softafford plot` on the sweep directory draws the scatter (Fig. 12).
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const test::CliResult plot = test::runCli({"plot", dir, "--out", dir + "/plots"});
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_GT(std::filesystem::file_size(dir + "/plots/sweep.png"), 10000u);
}

}  // namespace
}  // namespace softafford
