// SIGINT/SIGTERM during a world step that blocks: the core's watcher thread stops the
// actuator while the step is still running, the step aborts at its next interrupt check, and
// the run writes its outputs with stop_reason "interrupted" and exit status 128 + signal.
// The world records CLOCK_MONOTONIC timestamps; the test asserts the order of events (the
// stop comes before the step returns), never a duration.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "cli_runner.hpp"

namespace softafford {
namespace {

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// The events of the world's record, in order: (name, monotonic ns).
std::vector<std::pair<std::string, std::int64_t>> events(const std::string& path) {
  std::vector<std::pair<std::string, std::int64_t>> out;
  std::istringstream in(test::readFile(path));
  std::string name;
  std::int64_t ns = 0;
  while (in >> name >> ns) out.emplace_back(name, ns);
  return out;
}

struct InterruptedRun {
  int status = -1;
  std::string dir, record;
  std::int64_t signal_ns = 0, exit_ns = 0;
};

/// Runs toy_model_based with world step 3 blocking, sends `signal` once it blocks.
InterruptedRun interruptBlockedStep(int signal) {
  InterruptedRun r;
  const std::string base = test::freshDir("interrupt");
  r.dir = base + "/run";
  r.record = base + "/world.txt";
  const std::string out = base + "/stdout", err = base + "/stderr";
  const int pid = test::startCli({"run", std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml",
                                  "--out", r.dir, "--plugin-path", TEST_PLUGIN_DIR, "--set",
                                  "world.block_at_step=3", "--set", "world.record=" + r.record},
                                 out, err);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (test::readFile(r.record).find("blocked") == std::string::npos &&
         std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  r.signal_ns = nowNs();
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  r.exit_ns = nowNs();
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

void expectInterruptedRun(const InterruptedRun& r, int expected_status) {
  EXPECT_EQ(r.status, expected_status) << test::readFile(r.dir + "/run.log");
  // The order of events: the step blocked, the watcher stopped the actuator while the step
  // was still running (a stop only after the step would be a 20 s timeout, then "timeout"),
  // and the step then aborted at its next check.
  const auto e = events(r.record);
  ASSERT_GE(e.size(), 3u) << test::readFile(r.record);
  EXPECT_EQ(e[0].first, "blocked");
  EXPECT_EQ(e[1].first, "stop");
  EXPECT_EQ(e[2].first, "abort");
  for (const auto& [name, ns] : e) EXPECT_NE(name, "timeout");
  // Outputs are complete: the summary says why, and log.csv has the three finished steps.
  const YAML::Node summary = test::readJson(r.dir + "/summary.json");
  EXPECT_EQ(summary["stop_reason"].as<std::string>(), "interrupted");
  EXPECT_FALSE(summary["converged"].as<bool>());
  EXPECT_EQ(summary["steps"].as<int>(), 4);  // the 4th action was applied, its step aborted
  EXPECT_EQ(test::lineCount(r.dir + "/log.csv"), 3 + 1);
  EXPECT_NE(test::readFile(r.dir + "/run.log").find("interrupted after 4 steps"),
            std::string::npos);
  if (e.size() >= 2) {
    // Reported, not asserted (no timing asserts in tests).
    std::printf("signal -> actuator stop %.3f ms, signal -> exit %.3f ms\n",
                (e[1].second - r.signal_ns) * 1e-6, (r.exit_ns - r.signal_ns) * 1e-6);
  }
}

TEST(Interrupt, SigintStopsTheActuatorDuringABlockedWorldStep) {
  expectInterruptedRun(interruptBlockedStep(SIGINT), 130);
}

TEST(Interrupt, SigtermLikewiseWithItsOwnExitStatus) {
  expectInterruptedRun(interruptBlockedStep(SIGTERM), 143);
}

}  // namespace
}  // namespace softafford
