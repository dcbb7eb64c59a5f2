// `softafford run` with two ur arms against two fake UR controllers on 127.0.0.1: a
// protective stop ends the run with status 3, the reason in summary.json, every arm stopped
// and nothing lost from log.csv; SIGINT stops both fake arms through the core's watcher.
// The fake arms' clock is a ManualClock that stands still during a run, so the program's
// watchdog never fires because the machine stalled the run; the killed-process test lets W
// pass after the kill. The driver's stale-state limit is at its maximum (runArgs).
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "cli_runner.hpp"
#include "fake_ur_controller.hpp"

namespace softafford {
namespace {

using fakes::FakeUrController;
using fakes::FakeUrOptions;
using fakes::ManualClock;

FakeUrOptions atRest(const ManualClock& clock, int protective_after = -1) {
  FakeUrOptions o;
  o.initial_pose = {0.45, -0.2, 0.3, 0.0, 3.14159, 0.0};  // both contacts, each in its base
  o.protective_stop_after_updates = protective_after;
  o.clock = &clock;
  return o;
}

/// Waits (at most 10 s) until the fake has read the stop the run sent it: the CLI may exit
/// before the fake's thread has parsed the last bytes on its socket (seen on a loaded
/// machine). Every command sent before the stop has been read by then too.
bool stopArrived(const FakeUrController& arm) {
  return arm.waitFor([&] { return arm.armStop().has_value(); }, 10.0);
}

/// The run against the two fakes. Its limits on the wall clock are far above the stalls of a
/// loaded machine (0.33-0.38 s measured at load 16 on 2 cores, bench_pipeline_test.cpp): the
/// driver's stale_timeout at its maximum (5 s, the file's 1 s was seen to end a run), and
/// max_steps 6000 (60 s) so that only the fault or the signal a test waits for ends the run
/// (the file's 300 steps end it 3 s in).
std::vector<std::string> runArgs(const FakeUrController& a, const FakeUrController& b,
                                 const std::string& out) {
  return {"run",
          std::string(UR_CONFIG_DIR) + "/ur_bench.yaml",
          "--out",
          out,
          "--plugin-path",
          TEST_PLUGIN_DIR,
          "--realtime",
          "--set",
          "actuators[0].rtde_port=" + std::to_string(a.rtdePort()),
          "--set",
          "actuators[0].script_port=" + std::to_string(a.scriptPort()),
          "--set",
          "actuators[1].rtde_port=" + std::to_string(b.rtdePort()),
          "--set",
          "actuators[1].script_port=" + std::to_string(b.scriptPort()),
          "--set",
          "actuators[0].stale_timeout=5",
          "--set",
          "actuators[1].stale_timeout=5",
          "--set",
          "max_steps=6000"};
}

int followUpdates(const FakeUrController& fake) {
  int n = 0;
  for (const auto& u : fake.updates()) n += u.mode == 1;
  return n;
}

TEST(UrRun, AProtectiveStopEndsTheRunWithStatus3AndEveryArmStopped) {
  ManualClock clock;
  FakeUrController arm0(atRest(clock, 20)), arm1(atRest(clock));
  const std::string out = test::freshDir("ur-protective") + "/run";
  const test::CliResult r = test::runCli(runArgs(arm0, arm1, out), 120);
  ASSERT_EQ(r.status, 3) << r.out << r.err;
  const YAML::Node summary = test::readJson(out + "/summary.json");
  const std::string reason = summary["stop_reason"].as<std::string>();
  EXPECT_EQ(reason.rfind("fault: ur: ur 127.0.0.1:" + std::to_string(arm0.rtdePort()) +
                             ": protective stop (safety_status_bits 0x4)",
                         0),
            0u)
      << reason;
  const int steps = summary["steps"].as<int>();
  EXPECT_GE(steps, 20);  // the stop came with arm 0's 20th command
  ASSERT_TRUE(stopArrived(arm0));
  ASSERT_TRUE(stopArrived(arm1));
  // Nothing lost: one log row per completed step, and each arm got exactly those commands.
  EXPECT_EQ(test::lineCount(out + "/log.csv"), steps + 1);
  EXPECT_EQ(followUpdates(arm0), steps);
  EXPECT_EQ(followUpdates(arm1), steps);
  EXPECT_EQ(arm0.armStop()->reason, "protective stop");
  EXPECT_EQ(arm1.armStop()->reason, "stop command");  // the core stopped the other arm
  // Arm 1 moved 0.5 mm along its base +y per step and stopped there.
  EXPECT_NEAR(arm1.pose()[1], -0.2 + 0.0005 * steps, 1e-12);
  EXPECT_EQ(arm1.updates().back().mode, 2);
}

TEST(UrRun, SigintStopsBothFakeArms) {
  ManualClock clock;
  FakeUrController arm0(atRest(clock)), arm1(atRest(clock));
  const std::string base = test::freshDir("ur-sigint");
  const std::string out = base + "/run";
  const int pid = test::startCli(runArgs(arm0, arm1, out), base + "/stdout", base + "/stderr");
  const bool moving = arm0.waitFor([&] { return followUpdates(arm0) >= 10; }, 60.0);
  // The arm clock moves at the signal by 0.1 s (< W: the watchdog stays quiet), so a stop
  // stamped at or after signal_time reached the fake after the signal.
  clock.advance(0.1);
  const double signal_time = clock.now();
  kill(pid, SIGINT);
  const int status = test::waitCli(pid, 60);
  ASSERT_TRUE(moving) << test::readFile(base + "/stderr");
  EXPECT_EQ(status, 130) << test::readFile(base + "/stderr");
  EXPECT_EQ(test::readJson(out + "/summary.json")["stop_reason"].as<std::string>(), "interrupted");
  for (const FakeUrController* arm : {&arm0, &arm1}) {
    ASSERT_TRUE(stopArrived(*arm));
    EXPECT_EQ(arm->armStop()->reason, "stop command");
    EXPECT_GE(arm->armStop()->time, signal_time);
    // Stopped where the last follow command put it; nothing moved it after the stop.
    const auto updates = arm->updates();
    double last_follow_y = 0;
    for (const auto& u : updates)
      if (u.mode == 1) last_follow_y = u.target[1];
    EXPECT_NEAR(arm->pose()[1], last_follow_y, 1e-15);
  }
}

}  // namespace
}  // namespace softafford

namespace softafford {
namespace {

TEST(UrRun, ALostConnectionEndsTheRunWithStatus3AndNothingLost) {
  ManualClock clock;
  FakeUrController arm0(atRest(clock)), arm1(atRest(clock));
  const std::string out = test::freshDir("ur-lost") + "/run";
  std::thread cut([&] {
    if (arm1.waitFor([&] { return followUpdates(arm1) >= 10; }, 60.0)) arm1.disconnect();
  });
  const test::CliResult r = test::runCli(runArgs(arm0, arm1, out), 120);
  cut.join();
  ASSERT_EQ(r.status, 3) << r.out << r.err;
  const YAML::Node summary = test::readJson(out + "/summary.json");
  const std::string reason = summary["stop_reason"].as<std::string>();
  EXPECT_NE(
      reason.find("ur 127.0.0.1:" + std::to_string(arm1.rtdePort()) + ": RTDE connection lost"),
      std::string::npos)
      << reason;
  const int steps = summary["steps"].as<int>();
  EXPECT_GE(steps, 10);
  EXPECT_EQ(test::lineCount(out + "/log.csv"), steps + 1);
  // Still seen at 4 busy loops (1 in 38 runs; issue 22): what the fake got, to find out why.
  ASSERT_TRUE(stopArrived(arm0)) << r.err << "arm 0: " << arm0.updates().size()
                                 << " updates, the last of mode "
                                 << (arm0.updates().empty() ? -1 : arm0.updates().back().mode)
                                 << "; " << followUpdates(arm0) << " follow updates, " << steps
                                 << " steps";
  // Arm 0 is commanded before arm 1 in each step: it also got the failing step's command.
  EXPECT_EQ(followUpdates(arm0), steps + 1);
  EXPECT_EQ(arm0.armStop()->reason, "stop command");
}

TEST(UrRun, AKilledProcessIsStoppedByTheProgramsWatchdog) {
  ManualClock clock;
  FakeUrController arm0(atRest(clock)), arm1(atRest(clock));
  const std::string base = test::freshDir("ur-kill");
  const int pid =
      test::startCli(runArgs(arm0, arm1, base + "/run"), base + "/stdout", base + "/stderr");
  const bool moving = arm0.waitFor([&] { return followUpdates(arm0) >= 10; }, 60.0);
  kill(pid, SIGKILL);  // no stop(), no pause: only the program's watchdog is left
  EXPECT_EQ(test::waitCli(pid, 60), 128 + SIGKILL);
  ASSERT_TRUE(moving) << test::readFile(base + "/stderr");
  // The arm clock stood still during the run (every update is stamped 0). Now time passes
  // with no command: just short of W (0.2 s, the program's) both arms still follow (a negative
  // control), just past it the program's watchdog stops each.
  clock.advance(0.19);
  for (const FakeUrController* arm : {&arm0, &arm1}) {
    ASSERT_TRUE(arm->waitForArmStep(10.0));
    EXPECT_FALSE(arm->armStop());
  }
  clock.advance(0.02);
  for (const FakeUrController* arm : {&arm0, &arm1}) {
    ASSERT_TRUE(arm->waitFor([&] { return arm->armStop().has_value(); }, 30.0));
    const fakes::ArmStop stop = *arm->armStop();
    EXPECT_EQ(stop.reason, "watchdog");
    const auto updates = arm->updates();
    ASSERT_FALSE(updates.empty());
    EXPECT_EQ(updates.back().mode, 1);                          // never told to stop
    EXPECT_NEAR(stop.time - stop.last_update_time, 0.2, 1e-9);  // W of the program
    EXPECT_NEAR(arm->pose()[1], updates.back().target[1], 1e-15);
  }
}

}  // namespace
}  // namespace softafford
