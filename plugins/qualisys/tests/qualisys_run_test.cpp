// `softafford run` with the qualisys sensor against the fake QTM server: frames flowing keep
// the run going to max_steps; a stream that stalls becomes the core's stale-sensor fault,
// which stops every actuator and ends the run with exit status 3.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_runner.hpp"
#include "fake_qtm.hpp"

namespace softafford {
namespace {

using fakes::FakeQtm;

fakes::FakeQtmOptions bench() {
  fakes::FakeQtmOptions o;
  o.labels = {"right", "left"};
  o.positions_mm = {{50.f, 80.f, 0.f}, {50.f, 50.f, 0.f}};
  return o;
}

/// The run against the fake. Its limits on the wall clock are far above the stalls of a loaded
/// machine (0.33-0.38 s measured at load 16 on 2 cores, tests/fakes/bench_pipeline_test.cpp):
/// the core's sensor_timeout 5 s (the file's 2 s), the driver's frame_timeout 5 s (its default
/// 0.5 s drops and re-opens the connection) and connect_timeout `connect_timeout`.
std::vector<std::string> args(const std::string& dir, int port, int max_steps,
                              const std::string& record, double connect_timeout = 10.0) {
  return {"run",
          std::string(QUALISYS_CONFIG_DIR) + "/qualisys_bench.yaml",
          "--out",
          dir,
          "--plugin-path",
          TEST_PLUGIN_DIR,
          "--realtime",
          "--set",
          "sensor.port=" + std::to_string(port),
          "--set",
          "max_steps=" + std::to_string(max_steps),
          "--set",
          "actuators[0].record=" + record,
          "--set",
          "limits.sensor_timeout=5",
          "--set",
          "sensor.frame_timeout=5",
          "--set",
          "sensor.connect_timeout=" + std::to_string(connect_timeout)};
}

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(QualisysRun, AStreamingSensorKeepsTheRunGoingToMaxSteps) {
  FakeQtm fake(bench());
  const std::string dir = test::freshDir("qualisys_streaming");
  const test::CliResult r = test::runCli(args(dir, fake.port(), 30, dir + "/record.txt"));
  ASSERT_EQ(r.status, 1) << r.err;  // max_steps with the criterion not met: not a fault
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  EXPECT_EQ(summary["stop_reason"].as<std::string>(), "max_steps");
  EXPECT_EQ(summary["steps"].as<int>(), 30);
  EXPECT_GE(fake.framesSent(), 10u);  // 30 steps of 10 ms at 100 Hz: frames were used
  // The run stopped the stream cleanly (the fake may read it after the CLI has exited).
  EXPECT_TRUE(FakeQtm::waitFor([&] {
    const auto cmds = fake.commands();
    return !cmds.empty() && cmds.back() == "StreamFrames Stop";
  }));
}

TEST(QualisysRun, AStalledStreamIsASensorFaultThatStopsTheActuatorsWithStatus3) {
  FakeQtm fake(bench());
  fake.stallAfter(40);  // about 0.4 s of frames, then silence on an open connection
  const std::string dir = test::freshDir("qualisys_stale");
  const std::string record = dir + "/record.txt";
  const test::CliResult r = test::runCli(args(dir, fake.port(), 3000, record));
  ASSERT_EQ(r.status, 3) << r.err;
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  const auto reason = summary["stop_reason"].as<std::string>();
  EXPECT_NE(reason.find("fault: sensor data is stale"), std::string::npos) << reason;
  const int steps = summary["steps"].as<int>();
  EXPECT_GT(steps, 0);
  EXPECT_LT(steps, 3000);  // ended by the fault, not by max_steps
  EXPECT_EQ(fake.framesSent(), 40u);
  const auto rec = lines(record);
  ASSERT_FALSE(rec.empty());
  EXPECT_EQ(rec.back(), "stop");  // the actuator was stopped
  EXPECT_GE(rec.size(), 2u);      // after it had been commanded
}

TEST(QualisysRun, AnUnreachableServerEndsTheRunWithStatus3BeforeAnyCommand) {
  int port;
  {
    FakeQtm gone(bench());
    port = gone.port();
  }  // closed: connections are refused
  const std::string dir = test::freshDir("qualisys_unreachable");
  // connect_timeout 0.5 s: a refused connection fails at once, long before it.
  const test::CliResult r = test::runCli(args(dir, port, 30, dir + "/record.txt", 0.5));
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("qualisys: connecting to 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << r.err;
  // No actuator was commanded (a start fault stops them all, which the record shows), and
  // the summary says why the run ended.
  for (const std::string& line : lines(dir + "/record.txt"))
    EXPECT_EQ(line.rfind("stop", 0), 0u) << line;
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  EXPECT_EQ(summary["steps"].as<int>(), 0);
  EXPECT_NE(summary["stop_reason"].as<std::string>().find("fault: qualisys: connecting to"),
            std::string::npos);
}

}  // namespace
}  // namespace softafford
