// What a controller reports besides its action, end to end: its one-step prediction scored as
// log.csv's tracking_error (and summary.json's tracking_error_mean / tracking_error_steps),
// its per-step metrics as controller.NAME columns (and summary.json's controller_metrics),
// and the faults for reports of the wrong size. The toy model and the toy world are the same
// linear tissue unless the world's gain differs, so a linear prediction is exact there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cli_runner.hpp"

namespace softafford {
namespace {

struct ReportsRun {
  test::CliResult cli;
  std::string dir;
  YAML::Node summary;
  std::vector<std::string> header;
};

ReportsRun run(const std::vector<std::string>& sets) {
  ReportsRun r;
  r.dir = test::freshDir("reports");
  std::vector<std::string> args = {
      "run",           std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml",
      "--out",         r.dir,
      "--plugin-path", TEST_PLUGIN_DIR};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  r.cli = test::runCli(args);
  r.summary = test::readJson(r.dir + "/summary.json");
  std::istringstream in(test::readFile(r.dir + "/log.csv"));
  std::string line;
  std::getline(in, line);
  for (std::stringstream h(line); std::getline(h, line, ',');) r.header.push_back(line);
  return r;
}

/// Column `name` of log.csv (NaN for an empty cell); empty if there is no such column.
std::vector<double> column(const ReportsRun& r, const std::string& name) {
  const auto it = std::find(r.header.begin(), r.header.end(), name);
  if (it == r.header.end()) return {};
  const auto col = it - r.header.begin();
  std::istringstream in(test::readFile(r.dir + "/log.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream row(line + ",");  // a trailing empty cell still counts
    std::string cell;
    for (int i = 0; std::getline(row, cell, ','); ++i)
      if (i == col) values.push_back(cell.empty() ? NAN : std::stod(cell));
  }
  return values;
}

double maxOf(const std::vector<double>& xs, std::size_t from) {
  double m = 0.0;
  for (std::size_t i = from; i < xs.size(); ++i) m = std::max(m, xs[i]);
  return m;
}

TEST(ControllerReports, WithoutAPredictionTheColumnIsEmptyAndTheMeanNull) {
  const ReportsRun r = run({});
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  const auto tracking = column(r, "tracking_error");
  ASSERT_EQ(static_cast<int>(tracking.size()), r.summary["steps"].as<int>());
  for (double x : tracking) EXPECT_TRUE(std::isnan(x));
  EXPECT_TRUE(r.summary["tracking_error_mean"].IsNull());
  EXPECT_EQ(r.summary["tracking_error_steps"].as<int>(), 0);
  EXPECT_EQ(r.summary["controller_metrics"].size(), 0u);
  // No metric columns either: the header ends max_strain,tracking_error,time_*.
  const auto it = std::find(r.header.begin(), r.header.end(), "tracking_error");
  ASSERT_NE(it, r.header.end());
  EXPECT_EQ(*(it - 1), "max_strain");
  EXPECT_EQ((it + 1)->rfind("time_", 0), 0u);
}

TEST(ControllerReports, AnExactLinearPredictionOnTheSamePlantTracksToRoundOff) {
  const ReportsRun r = run({"controller.predict=linear"});
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  const auto tracking = column(r, "tracking_error");
  const int steps = r.summary["steps"].as<int>();
  ASSERT_EQ(static_cast<int>(tracking.size()), steps);
  EXPECT_TRUE(std::isnan(tracking[0]));  // no prediction before the first step
  // Model and plant are the same linear map and the features are the markers themselves:
  // only round-off remains (measured max 6.9e-18 m over 7 steps of up to 1e-3 m).
  EXPECT_LT(maxOf(tracking, 1), 1e-15);
  EXPECT_EQ(r.summary["tracking_error_steps"].as<int>(), steps - 1);
  EXPECT_LT(r.summary["tracking_error_mean"].as<double>(), 1e-15);
}

TEST(ControllerReports, AConstantOffsetInThePredictionIsTheTrackingError) {
  // 4 feature components, each predicted 1e-4 m too far: |offset| = 1e-4 * sqrt(4) = 2e-4 m.
  const ReportsRun r =
      run({"controller.predict=linear_offset", "controller.predict_offset=1.0e-4"});
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  const auto tracking = column(r, "tracking_error");
  ASSERT_GT(tracking.size(), 3u);
  EXPECT_TRUE(std::isnan(tracking[0]));
  for (std::size_t k = 1; k < tracking.size(); ++k) EXPECT_NEAR(tracking[k], 2e-4, 1e-15) << k;
  EXPECT_NEAR(r.summary["tracking_error_mean"].as<double>(), 2e-4, 1e-15);
  EXPECT_EQ(r.summary["tracking_error_steps"].as<int>(), static_cast<int>(tracking.size()) - 1);
}

TEST(ControllerReports, APlantStifferThanTheModelShowsInTheTrackingError) {
  // Negative control: the world moves 1.5x what the model predicts, so every step's error is
  // half the predicted feature change (measured mean 4.8e-4 m over 4 steps; they move 1 mm per
  // contact).
  const ReportsRun exact =
      run({"controller.predict=linear", "max_steps=5", "stop={loss_below: 0.0}"});
  const ReportsRun mismatch =
      run({"controller.predict=linear", "world.gain=1.5", "max_steps=5", "stop={loss_below: 0.0}"});
  ASSERT_EQ(mismatch.cli.status, 1) << mismatch.cli.err;
  const double mean = mismatch.summary["tracking_error_mean"].as<double>();
  EXPECT_GT(mean, 1e-5);
  EXPECT_LT(exact.summary["tracking_error_mean"].as<double>(), 1e-9 * mean);
}

TEST(ControllerReports, MetricsAreColumnsAndSummaryStatisticsOverFiniteValues) {
  const ReportsRun r = run({"controller.metrics=true"});
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  const auto step = column(r, "controller.step");
  const auto odd = column(r, "controller.odd_step");
  const auto norm = column(r, "controller.action_norm");
  const int n = r.summary["steps"].as<int>();
  ASSERT_EQ(static_cast<int>(step.size()), n);
  ASSERT_EQ(static_cast<int>(norm.size()), n);
  ASSERT_GT(n, 3);
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(step[k], k);
    if (k % 2 == 1) {
      EXPECT_EQ(odd[k], k);
    } else {
      EXPECT_TRUE(std::isnan(odd[k])) << k;  // NaN: an empty cell
    }
  }
  const YAML::Node m = r.summary["controller_metrics"];
  EXPECT_DOUBLE_EQ(m["step"]["mean"].as<double>(), (n - 1) / 2.0);
  EXPECT_DOUBLE_EQ(m["step"]["max"].as<double>(), n - 1);
  EXPECT_DOUBLE_EQ(m["step"]["sum"].as<double>(), n * (n - 1) / 2.0);
  double odd_sum = 0.0;
  int odd_count = 0;
  for (int k = 1; k < n; k += 2) odd_sum += k, ++odd_count;
  EXPECT_DOUBLE_EQ(m["odd_step"]["sum"].as<double>(), odd_sum);
  EXPECT_DOUBLE_EQ(m["odd_step"]["mean"].as<double>(), odd_sum / odd_count);
  double norm_sum = 0.0, norm_max = 0.0;
  for (double x : norm) norm_sum += x, norm_max = std::max(norm_max, x);
  // The column has 9 significant digits; the summary the full values.
  EXPECT_NEAR(m["action_norm"]["sum"].as<double>(), norm_sum, 1e-8 * norm_sum);
  EXPECT_NEAR(m["action_norm"]["max"].as<double>(), norm_max, 1e-8 * norm_max);
  EXPECT_NEAR(m["action_norm"]["mean"].as<double>(), norm_sum / n, 1e-8 * norm_sum / n);
  // Metrics do not change the run: the same steps and loss as without them.
  const ReportsRun plain = run({});
  EXPECT_EQ(plain.summary["steps"].as<int>(), n);
  EXPECT_EQ(plain.summary["final_loss"].as<double>(), r.summary["final_loss"].as<double>());
}

TEST(ControllerReports, APredictionOfTheWrongSizeIsAFaultNamingTheController) {
  const ReportsRun r = run({"controller.predict=wrong_size"});
  EXPECT_EQ(r.cli.status, 3) << r.cli.err;
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(),
            "fault: controller 'test_controller': predictedFeatures() has 5 entries, expected 4 "
            "(one per feature component) or none");
  EXPECT_EQ(r.summary["steps"].as<int>(), 0);  // checked before the first action
  EXPECT_NE(r.cli.err.find("all actuators stopped"), std::string::npos) << r.cli.err;
}

TEST(ControllerReports, MetricsOfTheWrongSizeAreAFaultNamingTheController) {
  const ReportsRun r = run({"controller.metrics=true", "controller.metrics_wrong_size=true"});
  EXPECT_EQ(r.cli.status, 3) << r.cli.err;
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(),
            "fault: controller 'test_controller': lastMetrics() has 2 values, expected 3 (one "
            "per metricNames() entry)");
  EXPECT_EQ(r.summary["steps"].as<int>(), 0);
}

}  // namespace
}  // namespace softafford
