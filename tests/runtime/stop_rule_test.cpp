// The stop rule: a pipeline without a stop criterion is a configuration error unless it is a
// fixed-duration run, which then counts as achieved at max_steps (exit status 0).
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"

namespace softafford {
namespace {

std::vector<std::string> runArgs(const std::string& dir, const std::string& stop) {
  return {"run",           std::string(TEST_CONFIG_DIR) + "/toy_bench.yaml",
          "--out",         dir,
          "--plugin-path", TEST_PLUGIN_DIR,
          "--set",         "stop=" + stop};
}

TEST(StopRule, FixedDurationRunIsAchievedAtMaxSteps) {
  const std::string dir = test::freshDir("fixed");
  const test::CliResult r = test::runCli(runArgs(dir, "{fixed_duration: true}"));
  ASSERT_EQ(r.status, 0) << r.err;
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  EXPECT_EQ(summary["stop_reason"].as<std::string>(), "fixed_duration");
  EXPECT_TRUE(summary["converged"].as<bool>());
  EXPECT_EQ(summary["steps"].as<int>(), 5);  // toy_bench's max_steps
  EXPECT_EQ(test::lineCount(dir + "/log.csv"), 5 + 1);
}

TEST(StopRule, NoCriterionIsALocatedConfigurationError) {
  const std::string dir = test::freshDir("nostop");
  const test::CliResult r = test::runCli(runArgs(dir, "{hold_steps: 2}"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--set #1:1:6: error: stop (pipeline): no stop criterion"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/summary.json"));  // nothing ran
}

TEST(StopRule, ACriterionThatIsNotMetStillEndsAtMaxStepsNotAchieved) {
  const std::string dir = test::freshDir("notmet");
  const test::CliResult r = test::runCli(runArgs(dir, "{loss_below: 1.0e-30}"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(test::readJson(dir + "/summary.json")["stop_reason"].as<std::string>(), "max_steps");
}

}  // namespace
}  // namespace softafford
