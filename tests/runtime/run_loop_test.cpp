// End to end with the test-only plugins: runs, logs, summaries, stop criteria, the safety
// filter and faults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "cli_runner.hpp"
#include "pipeline.hpp"
#include "plugin_registry.hpp"
#include "run_clock.hpp"
#include "run_logger.hpp"
#include "run_loop.hpp"

namespace softafford {
namespace {

std::string config(const std::string& name) {
  return std::string(TEST_CONFIG_DIR) + "/" + name;
}

struct RunOutcome {
  test::CliResult cli;
  std::string dir;
  YAML::Node summary;
};

RunOutcome run(const std::string& file, std::vector<std::string> extra = {}) {
  RunOutcome r;
  r.dir = test::freshDir("run");
  std::vector<std::string> args = {"run", config(file),    "--out",
                                   r.dir, "--plugin-path", TEST_PLUGIN_DIR};
  args.insert(args.end(), extra.begin(), extra.end());
  r.cli = test::runCli(args);
  if (std::filesystem::exists(r.dir + "/summary.json"))
    r.summary = test::readJson(r.dir + "/summary.json");
  return r;
}

/// Column `name` of log.csv as numbers.
std::vector<double> logColumn(const std::string& dir, const std::string& name) {
  std::istringstream in(test::readFile(dir + "/log.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto col = std::find(header.begin(), header.end(), name) - header.begin();
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int i = 0; std::getline(row, cell, ','); ++i)
      if (i == col) values.push_back(cell.empty() ? NAN : std::stod(cell));
  }
  return values;
}

TEST(RunLoop, ModelBasedPipelineConvergesAndWritesEveryOutput) {
  RunOutcome r = run("toy_model_based.yaml");
  ASSERT_EQ(r.cli.status, 0) << r.cli.out << r.cli.err;
  EXPECT_TRUE(r.summary["converged"].as<bool>());
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "feature_error_below");
  EXPECT_EQ(r.summary["name"].as<std::string>(), "toy_model_based");
  EXPECT_EQ(r.summary["plugins"]["model"].as<std::string>(), "test_model");
  EXPECT_EQ(r.summary["plugins"]["controller"].as<std::string>(), "test_controller");
  EXPECT_FALSE(r.summary["version"]["commit"].as<std::string>().empty());
  // Measured 7 steps (the 4 mm offset at a 1 mm bound, then the 0.5 gain's contraction to the
  // 1e-5 m stop; the toy plugins have no noise); bound 6-9.
  const int steps = r.summary["steps"].as<int>();
  EXPECT_GE(steps, 6);
  EXPECT_LE(steps, 9);
  // Every feature component within its bound: both markers within 1e-5 m of their targets.
  EXPECT_LT(r.summary["marker_rmse_m"].as<double>(), 1e-5);
  EXPECT_LT(r.summary["final_loss"].as<double>(), 2 * 0.5 * 4 * 1e-10);
  EXPECT_GT(r.summary["max_strain"].as<double>(), 1.0);
  // Per-stage statistics of one sample per step: 0 <= p50 <= p95 <= max and mean <= max.
  for (const char* stage :
       {"sense", "features", "control", "safety", "actuate", "model", "world", "log"}) {
    const YAML::Node t = r.summary["timing_ms"][stage];
    ASSERT_TRUE(t) << stage;
    EXPECT_GE(t["p50"].as<double>(), 0.0) << stage;
    EXPECT_LE(t["p50"].as<double>(), t["p95"].as<double>()) << stage;
    EXPECT_LE(t["p95"].as<double>(), t["max"].as<double>()) << stage;
    EXPECT_LE(t["mean"].as<double>(), t["max"].as<double>()) << stage;
  }
  EXPECT_GT(r.summary["loop_rate_hz"].as<double>(), 0.0);
  // The simulated clock never misses a deadline.
  EXPECT_EQ(r.summary["deadline_overruns"].as<int>(), 0);
  // One log row per applied action, plus the header.
  EXPECT_EQ(test::lineCount(r.dir + "/log.csv"), steps + 1);
  const auto loss = logColumn(r.dir, "loss");
  ASSERT_EQ(static_cast<int>(loss.size()), steps);
  EXPECT_LT(loss.back(), 0.01 * loss.front());
  // The resolved config has the defaults filled in and is itself a valid pipeline.
  const std::string resolved = test::readFile(r.dir + "/config.resolved.yaml");
  EXPECT_NE(resolved.find("sensor_timeout"), std::string::npos);
  EXPECT_NE(resolved.find("hold_steps"), std::string::npos);
  auto again =
      test::runCli({"validate", r.dir + "/config.resolved.yaml", "--plugin-path", TEST_PLUGIN_DIR});
  EXPECT_EQ(again.status, 0) << again.err;
}

TEST(RunLoop, ModelFreeControllerRunsWithoutAModel) {
  RunOutcome r = run("toy_model_free.yaml");
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "loss_reduction");
  EXPECT_LT(r.summary["final_loss"].as<double>(), 1e-6 * r.summary["initial_loss"].as<double>());
}

TEST(RunLoop, StopsOnLossBelow) {
  RunOutcome r = run("toy_model_based.yaml", {"--set", "stop={loss_below: 1.0e-8}"});
  ASSERT_EQ(r.cli.status, 0) << r.cli.err;
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "loss_below");
  EXPECT_LT(r.summary["final_loss"].as<double>(), 1e-8);
}

TEST(RunLoop, MaxStepsMeansTaskNotAchieved) {
  RunOutcome r = run("toy_model_based.yaml", {"--set", "max_steps=3"});
  EXPECT_EQ(r.cli.status, 1) << r.cli.err;
  EXPECT_FALSE(r.summary["converged"].as<bool>());
  EXPECT_EQ(r.summary["stop_reason"].as<std::string>(), "max_steps");
  EXPECT_EQ(r.summary["steps"].as<int>(), 3);
}

TEST(RunLoop, HoldStepsRequiresConsecutiveSteps) {
  RunOutcome once = run("toy_model_based.yaml");
  RunOutcome held = run("toy_model_based.yaml", {"--set", "stop.hold_steps=5"});
  ASSERT_EQ(held.cli.status, 0) << held.cli.err;
  EXPECT_EQ(held.summary["steps"].as<int>(), once.summary["steps"].as<int>() + 4);
}

TEST(SafetyFilter, ClampsAnOversizedActionToTheNormBound) {
  RunOutcome r =
      run("toy_model_based.yaml", {"--set", "controller.inject=oversize", "--set", "max_steps=5"});
  EXPECT_EQ(r.cli.status, 1) << r.cli.err;
  EXPECT_EQ(r.summary["clamped_actions"].as<int>(), 10);  // 2 contacts x 5 steps
  const auto x = logColumn(r.dir, "action0_x"), y = logColumn(r.dir, "action0_y");
  ASSERT_EQ(x.size(), 5u);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(std::hypot(x[i], y[i]), 0.001, 1e-12);
}

TEST(SafetyFilter, ClampsToMaxSpeedTimesDtWhenThatIsTighter) {
  // limits: max_action_norm 0.001 and max_speed 0.05 m/s at dt 0.01: 5e-4 m per step.
  RunOutcome r = run("toy_model_based.yaml", {"--set", "controller.inject=oversize", "--set",
                                              "max_steps=5", "--set", "limits.max_speed=0.05"});
  EXPECT_EQ(r.cli.status, 1) << r.cli.err;
  EXPECT_EQ(r.summary["clamped_actions"].as<int>(), 10);  // 2 contacts x 5 steps
  const auto x = logColumn(r.dir, "action1_x"), y = logColumn(r.dir, "action1_y");
  ASSERT_EQ(x.size(), 5u);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(std::hypot(x[i], y[i]), 5e-4, 1e-12);
}

/// The limits test_controller was handed, from its report_limits fault.
std::string limitsSeenByTheController(const std::vector<std::string>& limits) {
  std::vector<std::string> args = {"--set", "controller.inject=report_limits"};
  for (const std::string& l : limits) args.insert(args.end(), {"--set", "limits." + l});
  RunOutcome r = run("toy_model_based.yaml", args);
  EXPECT_EQ(r.cli.status, 3) << r.cli.err;
  const std::string reason = r.summary["stop_reason"].as<std::string>();
  const std::string prefix = "limits: ";
  const auto at = reason.find(prefix);
  return at == std::string::npos ? reason : reason.substr(at + prefix.size());
}

TEST(RunLoop, TheControllerGetsThePipelinesLimitsTyped) {
  // toy_model_based.yaml: limits {max_action_norm: 0.001}, dt 0.01.
  EXPECT_EQ(limitsSeenByTheController({}), "max_action_norm 0.001, strain none");
  // The per-step bound is min(max_action_norm, max_speed * dt): 0.02 m/s gives 2e-4 m...
  EXPECT_EQ(limitsSeenByTheController({"max_speed=0.02"}),
            "max_action_norm 0.00020000000000000001, strain none");
  // ... and 0.5 m/s (5e-3 m per step) leaves max_action_norm the bound.
  EXPECT_EQ(limitsSeenByTheController({"max_speed=0.5"}), "max_action_norm 0.001, strain none");
  EXPECT_EQ(limitsSeenByTheController({"strain_limit={measure: green, min: -0.25, max: 0.5}"}),
            "max_action_norm 0.001, strain green [-0.25, 0.5]");
}

TEST(RunLoop, ASingleActuatorDrivesEveryContact) {
  // toy_bench.yaml without its second actuator and without actuator_contacts: the one
  // actuator gets both contacts, each clamped to 5e-4 m, so each command has norm
  // sqrt(2) * 5e-4. With the map [[0], [1]] each actuator's command has norm 5e-4.
  const std::string record = test::freshDir("rec") + "/arm.txt";
  RunOutcome r =
      run("toy_bench.yaml", {"--set", "controller.inject=oversize", "--set", "max_steps=2", "--set",
                             "actuators=[{plugin: test_actuator, record: " + record + "}]", "--set",
                             "actuator_contacts=null"});
  EXPECT_EQ(r.cli.status, 1) << r.cli.err;
  EXPECT_EQ(test::readFile(record), "command 0.000707\ncommand 0.000707\nstop\n");
}

TEST(SafetyFilter, RejectsNaNAndStopsTheActuators) {
  const std::string record = test::freshDir("rec") + "/arm.txt";
  RunOutcome r =
      run("toy_bench.yaml", {"--set", "controller.inject=nan", "--set", "controller.inject_after=2",
                             "--set", "actuators[0].record=" + record});
  EXPECT_EQ(r.cli.status, 3) << r.cli.err;
  EXPECT_NE(r.summary["stop_reason"].as<std::string>().find("non-finite"), std::string::npos);
  EXPECT_EQ(r.summary["steps"].as<int>(), 2);
  const std::string log = test::readFile(record);
  EXPECT_EQ(log, "command 0.000500\ncommand 0.000500\nstop\n") << log;
}

TEST(SafetyFilter, StopsOnAStaleSensor) {
  RunOutcome r = run("toy_model_based.yaml",
                     {"--set", "world.stale_after=3", "--set", "limits.sensor_timeout=0.025"});
  EXPECT_EQ(r.cli.status, 3) << r.cli.err;
  const std::string reason = r.summary["stop_reason"].as<std::string>();
  EXPECT_NE(reason.find("stale"), std::string::npos) << reason;
  // Frames stop after command 3; the newest frame is then from t = 0.03, stale after 0.055.
  EXPECT_EQ(r.summary["steps"].as<int>(), 6);
}

TEST(RunLoop, ActuatorFaultStopsTheRun) {
  RunOutcome r = run("toy_model_based.yaml", {"--set", "world.fault_after=4"});
  EXPECT_EQ(r.cli.status, 3) << r.cli.err;
  EXPECT_NE(r.summary["stop_reason"].as<std::string>().find("injected fault"), std::string::npos);
  EXPECT_EQ(r.summary["steps"].as<int>(), 4);
  // Nothing is lost from the log: every applied step is there.
  EXPECT_EQ(test::lineCount(r.dir + "/log.csv"), 4 + 1);
}

TEST(RunLoop, InvalidMarkersHoldTheirLastValidValue) {
  RunOutcome r = run("toy_bench.yaml");
  EXPECT_EQ(r.cli.status, 1) << r.cli.err;
  const auto x = logColumn(r.dir, "marker0_x"), valid = logColumn(r.dir, "marker0_valid");
  ASSERT_EQ(x.size(), 5u);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(x[i], 0.05);  // never 1e9
  EXPECT_EQ(valid[1], 0.0);
  EXPECT_EQ(valid[0], 1.0);
}

TEST(RunLoop, AffordanceStageScoresTheConfiguredContacts) {
  RunOutcome r =
      run("toy_model_based.yaml",
          {"--set", "affordance={metric: {plugin: test_affordance}}", "--set", "max_steps=1"});
  ASSERT_TRUE(r.summary["affordance"]) << r.cli.err;
  // Analytic: markers 7 = (0.05, 0.025), 17 = (0.05, 0.075) (4x4 cells of 0.025 m); contacts
  // 12 = (0.05, 0.05), 14 = (0.1, 0.05); error -0.004 in x for both markers; radius 0.001.
  auto w = [](double dx, double dy) { return std::exp(-(dx * dx + dy * dy) / (0.05 * 0.05)); };
  const double c0 = w(0.0, -0.025) + w(0.0, 0.025), c1 = w(-0.05, -0.025) + w(-0.05, 0.025);
  const double expected = 0.001 * 0.004 * (c0 + c1);
  EXPECT_NEAR(r.summary["affordance"]["score"].as<double>(), expected, 1e-12);
}

}  // namespace
}  // namespace softafford

namespace softafford {
namespace {

TEST(RunLoop, RealtimeClockPacesTheLoopAtDt) {
  // 20 steps at dt = 0.01 s on the wall clock take at least 0.19 s: the loop may never run
  // faster than 1/dt (a lower bound that sleep_until guarantees, not a speed measurement).
  // That the loop waits for each step k at k dt, not slower, is RunLoopClock's test below.
  RunOutcome r = run("toy_model_based.yaml",
                     {"--realtime", "--set", "max_steps=20", "--set", "stop={loss_below: 0.0}"});
  EXPECT_EQ(r.cli.status, 1) << r.cli.err;
  EXPECT_EQ(r.summary["steps"].as<int>(), 20);
  EXPECT_LE(r.summary["loop_rate_hz"].as<double>(), 20.0 / 0.19);
}

// A clock on which each control step's work takes `work` seconds of run time: waitForStep
// first adds the previous step's work, then waits until the deadline (an overrun when it has
// passed already). Records every wait.
class ScriptedClock final : public core::RunClock {
 public:
  explicit ScriptedClock(double work) : work_(work) {}
  double now() const override { return now_; }
  void start() override {
    now_ = 0.0;
    waits.clear();
  }
  bool waitForStep(int step, double dt) override {
    if (!waits.empty()) now_ += work_;
    waits.emplace_back(step, dt);
    if (now_ > step * dt + 1e-12) return false;
    now_ = step * dt;
    return true;
  }
  std::vector<std::pair<int, double>> waits;

 private:
  double work_;
  double now_ = 0.0;
};

struct InProcessRun {
  core::RunResult result;
  std::string dir;
};

InProcessRun runWithClock(core::RunClock& clock, const std::vector<std::string>& overrides) {
  core::RunLogger logger;
  core::PluginRegistry registry({TEST_PLUGIN_DIR}, logger);
  auto pipeline = core::buildPipeline(
      core::loadPipelineConfig(config("toy_model_based.yaml"), overrides, registry), registry);
  InProcessRun run;
  run.dir = test::freshDir("clock");
  core::RunOptions options;
  options.out_dir = run.dir;
  options.clock = &clock;
  run.result = core::runPipeline(*pipeline, options, logger);
  return run;
}

TEST(RunLoopClock, WaitsForStepKAtKTimesDtAndRunsOnTheClocksTime) {
  // Work of 0.4 dt per step: every deadline is met. A loop paced at 2 dt (or skipping steps)
  // would ask for other deadlines; one that ignored the clock would log other times.
  ScriptedClock clock(0.004);
  const InProcessRun run = runWithClock(clock, {"max_steps=20", "stop={loss_below: 0.0}"});
  EXPECT_EQ(run.result.steps, 20);
  EXPECT_EQ(run.result.deadline_overruns, 0);
  // Steps 0..20: the last wait precedes the max_steps check.
  ASSERT_EQ(clock.waits.size(), 21u);
  for (int k = 0; k <= 20; ++k) {
    EXPECT_EQ(clock.waits[k].first, k);
    EXPECT_EQ(clock.waits[k].second, 0.01);
  }
  const auto t = logColumn(run.dir, "t");
  ASSERT_EQ(t.size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(t[k], 0.01 * k, 1e-12) << "step " << k;
}

TEST(RunLoopClock, CountsEachMissedDeadline) {
  // Work of 1.5 dt per step: from step 1 on every deadline has passed when the loop asks.
  ScriptedClock clock(0.015);
  const InProcessRun run = runWithClock(clock, {"max_steps=20", "stop={loss_below: 0.0}"});
  EXPECT_EQ(run.result.steps, 20);
  ASSERT_EQ(clock.waits.size(), 21u);
  EXPECT_EQ(run.result.deadline_overruns, 20);
  // The loop's time is the clock's (late) time: step k runs at 1.5 k dt.
  const auto t = logColumn(run.dir, "t");
  ASSERT_EQ(t.size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(t[k], 0.015 * k, 1e-12) << "step " << k;
}

TEST(RunLoopClock, WallClockSleepsUntilTheDeadlineAndReportsAPassedOne) {
  // Lower bounds only (sleep_until never returns early); no upper bound on a shared machine.
  auto clock = core::makeWallClock();
  clock->start();
  EXPECT_TRUE(clock->waitForStep(5, 0.002));
  EXPECT_GE(clock->now(), 0.01);
  EXPECT_FALSE(clock->waitForStep(2, 0.002));  // 4 ms, long past
}

}  // namespace
}  // namespace softafford
