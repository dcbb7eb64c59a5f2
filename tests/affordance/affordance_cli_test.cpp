// `softafford affordance`: its outputs, and bad input located in the file with exit 2.
#include <gtest/gtest.h>

#include <fstream>
#include <ostream>
#include <regex>
#include <sstream>

#include "cli_runner.hpp"

namespace softafford {
namespace {

std::string config(const std::string& name) {
  return std::string(AFFORDANCE_CONFIG_DIR) + "/" + name;
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

TEST(AffordanceCli, WritesTheRankingBestFirstAndItsSummary) {
  const std::string dir = test::freshDir("ranking");
  const test::CliResult r = test::runCli(
      {"affordance", config("ranking_27.yaml"), "--out", dir, "--plugin-path", TEST_PLUGIN_DIR});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = readCsv(dir + "/ranking.csv");
  ASSERT_EQ(rows.size(), 326u);  // header + C(27, 2) - 26 pairs closer than 0.02 m
  EXPECT_EQ(rows[0], (std::vector<std::string>{"rank", "contacts", "affordance", "area_metric",
                                               "per_contact"}));
  for (std::size_t k = 2; k < rows.size(); ++k)
    ASSERT_GE(std::stod(rows[k - 1][2]), std::stod(rows[k][2])) << k;
  // The per-contact terms of the test metric sum to its score.
  std::stringstream terms(rows[1][4]);
  double a = 0, b = 0;
  terms >> a >> b;
  EXPECT_NEAR(a + b, std::stod(rows[1][2]), 1e-9 * std::stod(rows[1][2]));
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  EXPECT_EQ(summary["scored"].as<int>(), 325);
  EXPECT_EQ(summary["filtered_out"].as<int>(), 26);
  EXPECT_EQ(summary["candidates"].as<int>(), 27);
  EXPECT_EQ(summary["jacobian"].as<std::string>(), "superposition");
  EXPECT_TRUE(summary["greens_functions"].as<bool>());
  EXPECT_EQ(summary["model_solves"].as<int>(), 1);
  const std::string best = summary["best"]["contacts"][0].as<std::string>() + " " +
                           summary["best"]["contacts"][1].as<std::string>();
  EXPECT_EQ(best, rows[1][1]);
  // Measured: 113 115 (the top edge above the markers 83 and 93).
  EXPECT_EQ(best, "113 115");
}

struct BadCase {
  const char* name;
  const char* from;  // text of ranking_27.yaml to replace
  const char* to;
  const char* key;      // the located key path
  const char* message;  // part of the message
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

class AffordanceBadInput : public testing::TestWithParam<BadCase> {};

TEST_P(AffordanceBadInput, IsLocatedInTheFileWithExitTwo) {
  const BadCase& c = GetParam();
  std::string text = test::readFile(config("ranking_27.yaml"));
  const std::size_t at = text.find(c.from);
  ASSERT_NE(at, std::string::npos) << c.from;
  text.replace(at, std::string(c.from).size(), c.to);
  const std::string dir = test::freshDir(std::string("bad_") + c.name);
  const std::string file = dir + "/bad.yaml";
  test::writeFile(file, text);
  const test::CliResult r =
      test::runCli({"affordance", file, "--out", dir + "/out", "--plugin-path", TEST_PLUGIN_DIR});
  EXPECT_EQ(r.status, 2) << r.err;
  const std::regex located(
      std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
      ":[0-9]+:[0-9]+: error: " + c.key);
  EXPECT_TRUE(std::regex_search(r.err, located)) << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, AffordanceBadInput,
    testing::Values(
        BadCase{"unknown_node", "nodes: [11, 22, 33,", "nodes: [11, 500, 33,",
                R"(affordance\.candidates\[0\]\.nodes\[1\])", "out of range"},
        BadCase{"fixed_node", "nodes: [11, 22, 33,", "nodes: [11, 5, 33,",
                R"(affordance\.candidates\[0\]\.nodes\[1\])", "is a fixed node"},
        BadCase{"repeated_node", "nodes: [21, 32,", "nodes: [21, 11,",
                R"(affordance\.candidates\[1\]\.nodes\[1\])", "listed twice"},
        BadCase{"l_too_large", "contacts_per_combination: 2", "contacts_per_combination: 28",
                R"(affordance\.contacts_per_combination)", "at most the number of candidates"},
        BadCase{"too_many_combinations", "contacts_per_combination: 2",
                "contacts_per_combination: 2\n  max_combinations: 300",
                R"(affordance\.max_combinations)", "351 combinations"},
        BadCase{"inward_too_large", "inward_radius: 5.0e-5\n    - nodes: [21",
                "inward_radius: 2.0e-4\n    - nodes: [21",
                R"(affordance\.candidates\[0\]\.inward_radius)", "less than the outward radius"},
        BadCase{"both_sources", "- nodes: [111,", "- boundary: {every: 2}\n      nodes: [111,",
                R"(affordance\.candidates\[2\])", "exactly one of `nodes` and `boundary`"},
        BadCase{"unknown_choice", "min_distance: 0.02", "min_distance: 0.02\n  jacobian: fast",
                R"(affordance\.jacobian)", "superposition"}),
    [](const testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(AffordanceCli, AutoWithoutThePerCombinationCountIsAnError) {
  std::string text = test::readFile(config("ranking_27.yaml"));
  text.replace(text.find("contacts: [55, 98]"), 18, "contacts: auto");
  text.replace(text.find("  contacts_per_combination: 2\n"), 30, "");
  const std::string dir = test::freshDir("auto_no_l");
  test::writeFile(dir + "/bad.yaml", text);
  const test::CliResult r =
      test::runCli({"validate", dir + "/bad.yaml", "--plugin-path", TEST_PLUGIN_DIR});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: contacts (pipeline): `auto` needs"), std::string::npos) << r.err;
}

// A `contacts: auto` run says which combination it ran: summary.json's `contacts` is the
// ranking's best (`softafford affordance` on the same file), here a mirror pair of the case
// symmetric about y = x.
TEST(AffordanceCli, AnAutoRunNamesTheContactsItRan) {
  const std::string ranking = test::freshDir("auto_ranking"), run = test::freshDir("auto_run");
  const test::CliResult ranked = test::runCli(
      {"affordance", config("symmetric.yaml"), "--out", ranking, "--plugin-path", TEST_PLUGIN_DIR});
  ASSERT_EQ(ranked.status, 0) << ranked.err;
  const test::CliResult r = test::runCli({"run", config("symmetric.yaml"), "--out", run, "--set",
                                          "max_steps=2", "--plugin-path", TEST_PLUGIN_DIR});
  ASSERT_TRUE(r.status == 0 || r.status == 1) << r.err;
  const YAML::Node best = test::readJson(ranking + "/summary.json")["best"]["contacts"];
  const YAML::Node ran = test::readJson(run + "/summary.json")["contacts"];
  ASSERT_EQ(ran.size(), 2u);
  ASSERT_EQ(best.size(), 2u);
  EXPECT_EQ(ran[0].as<int>(), best[0].as<int>());
  EXPECT_EQ(ran[1].as<int>(), best[1].as<int>());
  EXPECT_NE(ran[0].as<int>(), ran[1].as<int>());
}

}  // namespace
}  // namespace softafford
