// Fig. 7 data and figure: `softafford affordance` with the minkowski metric writes the
// manipulability sets of the best and of requested combinations (manipulability_sets.json),
// checked against independent computations from the file itself and the ranking (shoelace
// areas, the Minkowski sum's support = the sum of supports, Brunn-Minkowski, the ranking's
// score and area metric); `softafford plot` draws manipulability_sets.png from it. And a
// `contacts: auto` run scores its contacts as the ranking scored its best (candidate action
// sets, the ranking's Jacobian mode); a sweep writes its best combination's sets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "cli_runner.hpp"
#include "png_file.hpp"

namespace fs = std::filesystem;

namespace softafford {
namespace {

using Points = std::vector<std::pair<double, double>>;

std::string config(const std::string& name) {
  return std::string(AFFORDANCE_CONFIG_DIR) + "/" + name;
}

const std::vector<std::string> kMinkowski = {"--set", "affordance.metric={plugin: minkowski}",
                                             "--plugin-path", TEST_PLUGIN_DIR};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

Points points(const YAML::Node& list) {
  Points out;
  for (const auto& v : list) out.emplace_back(v[0].as<double>(), v[1].as<double>());
  return out;
}

double shoelace(const Points& p) {
  double twice = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& [ax, ay] = p[k];
    const auto& [bx, by] = p[(k + 1) % p.size()];
    twice += ax * by - ay * bx;
  }
  return 0.5 * twice;
}

double support(const Points& p, double ux, double uy) {
  double best = -1e300;
  for (const auto& [x, y] : p) best = std::max(best, ux * x + uy * y);
  return best;
}

/// ranking.csv rows: contacts text -> (rank, affordance, area_metric).
struct RankingRow {
  int rank = 0;
  double affordance = 0.0, area = 0.0;
};
std::map<std::string, RankingRow> readRanking(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, RankingRow> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string rank, contacts, affordance, area;
    std::getline(ss, rank, ',');
    std::getline(ss, contacts, ',');
    std::getline(ss, affordance, ',');
    std::getline(ss, area, ',');
    rows[contacts] = {std::stoi(rank), std::stod(affordance), std::stod(area)};
  }
  return rows;
}

class ManipulabilitySetsFile : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::freshDir("sets");
    const test::CliResult r = test::runCli(
        with({"affordance", config("ranking_27.yaml"), "--out", dir_, "--show-sets", "55,98"},
             kMinkowski));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static std::string dir_;
};
std::string ManipulabilitySetsFile::dir_;

TEST_F(ManipulabilitySetsFile, NamesTheBestAndTheRequestedCombinationAsRanked) {
  const YAML::Node sets = test::readJson(dir_ + "/manipulability_sets.json");
  const YAML::Node summary = test::readJson(dir_ + "/summary.json");
  const auto ranking = readRanking(dir_ + "/ranking.csv");
  EXPECT_EQ(sets["dimension"].as<int>(), 2);
  EXPECT_EQ(sets["jacobian"].as<std::string>(), "superposition");
  const YAML::Node combinations = sets["combinations"];
  ASSERT_EQ(combinations.size(), 2u);
  EXPECT_EQ(combinations[0]["label"].as<std::string>(), "best");
  EXPECT_EQ(combinations[0]["rank"].as<int>(), 1);
  EXPECT_EQ(combinations[0]["contacts"][0].as<int>(), summary["best"]["contacts"][0].as<int>());
  EXPECT_EQ(combinations[0]["contacts"][1].as<int>(), summary["best"]["contacts"][1].as<int>());
  EXPECT_EQ(combinations[1]["label"].as<std::string>(), "requested");
  EXPECT_EQ(combinations[1]["contacts"][0].as<int>(), 55);
  EXPECT_EQ(combinations[1]["contacts"][1].as<int>(), 98);
  for (const auto& c : combinations) {
    const std::string key =
        c["contacts"][0].as<std::string>() + " " + c["contacts"][1].as<std::string>();
    ASSERT_TRUE(ranking.count(key)) << key;
    const RankingRow& row = ranking.at(key);
    EXPECT_EQ(c["rank"].as<int>(), row.rank) << key;
    // Re-scored from Jacobians of the two contacts alone (the ranking's came from the 27
    // candidates' Green's functions): measured relative differences 3.6e-10 (best) and
    // 1.9e-7 (55 98); area metric 7e-10 and 3.5e-8.
    EXPECT_NEAR(c["affordance"].as<double>(), row.affordance, 1e-6 * row.affordance) << key;
    // The area metric (eq. 29) is the sum over markers of the sums' areas; the ranking's
    // came through the metric's score(), these through manipulabilitySets().
    double areas = 0.0;
    for (const auto& m : c["markers"]) areas += m["sum_area"].as<double>();
    EXPECT_NEAR(areas, row.area, 1e-6 * row.area) << key;
    EXPECT_NEAR(c["area_metric"].as<double>(), row.area, 1e-6 * row.area) << key;
  }
}

TEST_F(ManipulabilitySetsFile, PolygonsAgreeWithTheirAreasAndSupports) {
  const YAML::Node combinations =
      test::readJson(dir_ + "/manipulability_sets.json")["combinations"];
  int checked = 0;
  for (const auto& c : combinations) {
    ASSERT_EQ(c["action_sets"].size(), 2u);
    // The candidates' K-vertex half-balls (K = 32) are inscribed in the convex hull of the
    // outward half-disk r = 0.2 mm and the inward disk rho = 0.05 mm: pi r^2 / 2 plus, on
    // the inward side, two tangent triangles rho sqrt(r^2 - rho^2) and the sector
    // rho^2 (pi - 2 acos(rho / r)) / 2: 7.3147e-8 m^2. Measured 7.27245e-8 (0.58 % below,
    // as the K-gon of a disk).
    const double r = 2e-4, rho = 5e-5, pi = std::numbers::pi;
    const double hull = 0.5 * pi * r * r + rho * std::sqrt(r * r - rho * rho) +
                        0.5 * rho * rho * (pi - 2 * std::acos(rho / r));
    for (const auto& set : c["action_sets"]) {
      const double area = shoelace(points(set));
      EXPECT_GT(area, 0.99 * hull);
      EXPECT_LT(area, hull);
    }
    ASSERT_EQ(c["markers"].size(), 2u);
    for (const auto& m : c["markers"]) {
      const Points a = points(m["contact_sets"][0]), b = points(m["contact_sets"][1]);
      const Points sum = points(m["sum"]);
      const double area_a = m["contact_areas"][0].as<double>();
      const double area_b = m["contact_areas"][1].as<double>();
      const double area_sum = m["sum_area"].as<double>();
      ASSERT_GT(area_a, 0.0);
      ASSERT_GT(area_b, 0.0);
      EXPECT_NEAR(shoelace(a), area_a, 1e-9 * area_a);
      EXPECT_NEAR(shoelace(b), area_b, 1e-9 * area_b);
      EXPECT_NEAR(shoelace(sum), area_sum, 1e-9 * area_sum);
      // Brunn-Minkowski, and the support function of a Minkowski sum.
      EXPECT_GE(area_sum, std::pow(std::sqrt(area_a) + std::sqrt(area_b), 2) * (1 - 1e-9));
      double scale = 0.0;
      for (const auto& [x, y] : sum) scale = std::max(scale, std::hypot(x, y));
      for (int k = 0; k < 36; ++k) {
        const double angle = 2 * std::numbers::pi * (k + 0.25) / 36;
        const double ux = std::cos(angle), uy = std::sin(angle);
        EXPECT_NEAR(support(sum, ux, uy), support(a, ux, uy) + support(b, ux, uy), 1e-9 * scale);
      }
      // The reach is the sum's support along the direction.
      const double wx = m["direction"][0].as<double>(), wy = m["direction"][1].as<double>();
      const double norm = std::hypot(wx, wy);
      ASSERT_GT(norm, 0.0);
      // (the file has 10 significant digits)
      EXPECT_NEAR(m["reach"].as<double>(), support(sum, wx / norm, wy / norm), 1e-9 * scale);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
}

TEST_F(ManipulabilitySetsFile, PlotDrawsThemIntoAPng) {
  if (!test::haveMatplotlib()) GTEST_SKIP() << "skipped: /usr/bin/python3 has no matplotlib";
  const std::string out = test::freshDir("sets-plot");
  const test::CliResult r = test::runCli({"plot", dir_, "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(test::isPng(out + "/manipulability_sets.png")) << r.out;
  EXPECT_FALSE(fs::exists(out + "/loss.png"));
}

TEST(ManipulabilitySetsCli, BadRequestsAndAMetricWithoutSets) {
  const std::string dir = test::freshDir("sets-bad");
  for (const char* bad : {"55,500", "55,abc", "55,55"}) {
    const test::CliResult r = test::runCli(with(
        {"affordance", config("ranking_27.yaml"), "--out", dir, "--show-sets", bad}, kMinkowski));
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--show-sets"), std::string::npos) << r.err;
  }
  // The test metric has no sets: no file, and `plot` says which file it expected.
  const test::CliResult r = test::runCli(
      {"affordance", config("ranking_27.yaml"), "--out", dir, "--plugin-path", TEST_PLUGIN_DIR});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/manipulability_sets.json"));
  EXPECT_NE(r.out.find("no manipulability sets"), std::string::npos) << r.out;
  const test::CliResult plot = test::runCli({"plot", dir, "--out", dir + "/plots"});
  EXPECT_EQ(plot.status, 2);
  EXPECT_NE(plot.err.find(dir + "/manipulability_sets.json: error: expected the ranking's "
                                "manipulability sets"),
            std::string::npos)
      << plot.err;
}

// A sweep writes the best combination's sets too: the pair of sweep.csv's largest
// affordance (the sweep's runs are cut to one step: only the ranking matters here).
TEST(ManipulabilitySetsCli, ASweepWritesTheBestCombinationsSets) {
  const std::string dir = test::freshDir("sets-sweep");
  const test::CliResult r = test::runCli(with(
      {"sweep", config("sweep_subset.yaml"), "--out", dir, "--jobs", "2", "--set", "max_steps=1"},
      kMinkowski));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream table(dir + "/sweep.csv");
  std::string line, best;
  double largest = -1.0;
  std::getline(table, line);
  while (std::getline(table, line)) {
    std::stringstream ss(line);
    std::string contacts, affordance;
    std::getline(ss, contacts, ',');
    std::getline(ss, affordance, ',');
    if (std::stod(affordance) > largest) largest = std::stod(affordance), best = contacts;
  }
  const YAML::Node c = test::readJson(dir + "/manipulability_sets.json")["combinations"];
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0]["contacts"][0].as<std::string>() + " " + c[0]["contacts"][1].as<std::string>(),
            best);
  EXPECT_EQ(c[0]["rank"].as<int>(), 1);
  EXPECT_NEAR(c[0]["affordance"].as<double>(), largest, 1e-6 * largest);
}

// Before this was fixed the run scored balls of max_action_norm with all contacts held:
// 4.05e-7 against the ranking's 5.52e-7 for the best pair of configs/paper/
// affordance_83_93.yaml, and on this file 4.054e-8 against 5.517e-8 (superposition; that
// build fails this test). Measured now: relative 3.6e-10 (superposition, 113 115) and 2.9e-9
// (exact, 76 115).
TEST(ManipulabilitySetsCli, AnAutoRunScoresItsContactsAsTheRankingDid) {
  for (const char* mode : {"superposition", "exact"}) {
    const std::string ranking = test::freshDir(std::string("auto-score-ranking-") + mode);
    const std::string run = test::freshDir(std::string("auto-score-run-") + mode);
    const std::vector<std::string> common =
        with({"--set", "contacts=auto", "--set", std::string("affordance.jacobian=") + mode},
             kMinkowski);
    const test::CliResult ranked =
        test::runCli(with({"affordance", config("ranking_27.yaml"), "--out", ranking}, common));
    ASSERT_EQ(ranked.status, 0) << ranked.err;
    const test::CliResult r = test::runCli(
        with({"run", config("ranking_27.yaml"), "--out", run, "--set", "max_steps=1"}, common));
    ASSERT_TRUE(r.status == 0 || r.status == 1) << r.err;
    const YAML::Node best = test::readJson(ranking + "/summary.json")["best"];
    const YAML::Node summary = test::readJson(run + "/summary.json");
    EXPECT_EQ(summary["contacts"][0].as<int>(), best["contacts"][0].as<int>());
    EXPECT_EQ(summary["contacts"][1].as<int>(), best["contacts"][1].as<int>());
    const double expected = best["affordance"].as<double>();
    EXPECT_NEAR(summary["affordance"]["score"].as<double>(), expected, 1e-6 * expected) << mode;
  }
}

}  // namespace
}  // namespace softafford
