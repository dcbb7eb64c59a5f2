// Controller::lastStatus() in the run's outputs: a controller that reports a status gets a
// row per step in controller_status.csv; log.csv is the same as without it; a controller
// without a status leaves no such file.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli_runner.hpp"

namespace softafford {
namespace {

struct StatusRun {
  test::CliResult cli;
  std::string dir;
};

StatusRun run(const std::vector<std::string>& sets) {
  StatusRun r;
  r.dir = test::freshDir("status");
  std::vector<std::string> args = {
      "run",           std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml",
      "--out",         r.dir,
      "--plugin-path", TEST_PLUGIN_DIR,
      "--set",         "max_steps=4",
      "--set",         "stop={loss_below: 0.0}"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  r.cli = test::runCli(args);
  return r;
}

/// log.csv without its time_*_ms columns (wall-clock; the last columns of every row).
std::string logWithoutTimes(const std::string& dir) {
  std::istringstream in(test::readFile(dir + "/log.csv"));
  std::string out;
  int kept_columns = -1;
  for (std::string line; std::getline(in, line);) {
    std::stringstream cells(line);
    std::string cell;
    for (int column = 0; std::getline(cells, cell, ','); ++column) {
      if (kept_columns < 0 && cell.rfind("time_", 0) == 0) kept_columns = column;
      if (kept_columns >= 0 && column >= kept_columns) break;
      out += cell + ",";
    }
    out += "\n";
  }
  return out;
}

TEST(ControllerStatus, AReportedStatusIsWrittenPerStepAndLogCsvDoesNotChange) {
  const StatusRun plain = run({}), with = run({"controller.status=descent"});
  ASSERT_EQ(plain.cli.status, 1) << plain.cli.err;  // loss_below 0 is never met: max_steps
  ASSERT_EQ(with.cli.status, 1) << with.cli.err;
  EXPECT_FALSE(std::filesystem::exists(plain.dir + "/controller_status.csv"));
  std::istringstream in(test::readFile(with.dir + "/controller_status.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);  // header + 4 steps
  EXPECT_EQ(lines[0], "step,t,status");
  for (int k = 0; k < 4; ++k) {
    const std::string prefix = std::to_string(k) + "," +
                               (k == 0 ? "0" : "0.0" + std::to_string(k)) + ",\"descent step " +
                               std::to_string(k) + ", |a| ";
    EXPECT_EQ(lines[k + 1].rfind(prefix, 0), 0u) << lines[k + 1];
  }
  // The action-norm in the status is the controller's unfiltered one (the gain-0.5 descent
  // step on the toy tissue: finite, non-zero).
  EXPECT_EQ(lines[1].find("|a| 0.000e+00"), std::string::npos) << lines[1];
  EXPECT_EQ(logWithoutTimes(with.dir), logWithoutTimes(plain.dir));
  EXPECT_FALSE(logWithoutTimes(plain.dir).empty());
}

TEST(ControllerStatus, OutputLogFalseWritesNoStatusEither) {
  const StatusRun r = run({"controller.status=descent", "output={log: false}"});
  ASSERT_EQ(r.cli.status, 1) << r.cli.err;
  EXPECT_FALSE(std::filesystem::exists(r.dir + "/log.csv"));
  EXPECT_FALSE(std::filesystem::exists(r.dir + "/controller_status.csv"));
}

}  // namespace
}  // namespace softafford
