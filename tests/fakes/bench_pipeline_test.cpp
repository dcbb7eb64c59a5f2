// The hardware pipelines of configs/hardware/ end to end against the fakes: `softafford run
// FILE --realtime` with `--set` pointing its qualisys sensor and both ur arms at loopback
// (bench_rig.hpp). The fake arms move to the driver's targets, the phantom behind them
// (bench_tissue.hpp: a sim_tissue world stepped from the arms' poses) deforms, and the fake
// QTM streams its markers back: the loop closes through both drivers and both protocols.
// Asserted: the task is achieved, on the measured features (summary.json) and on the
// phantom's true markers; the arms moved in their own base frames and were stopped.
#include <gtest/gtest.h>

#include <cmath>

#include "bench_rig.hpp"
#include "cli_runner.hpp"

namespace softafford::fakes {
namespace {

struct BenchRun {
  test::CliResult cli;
  YAML::Node summary;
  std::string out;
};

std::vector<double> asVector(const YAML::Node& node) {
  return node.as<std::vector<double>>();
}

BenchRun runOnBench(BenchRig& rig, const std::string& config, const std::string& name) {
  BenchRun run;
  run.out = test::freshDir(name) + "/run";
  std::vector<std::string> args = {"run", std::string(CONFIG_DIR) + "/" + config, "--realtime",
                                   "--out", run.out};
  for (const std::string& a : rig.loopbackOverrides()) args.push_back(a);
  // The files' time limits are the real bench's (0.2-0.25 s); a loaded test machine stalls a
  // process for longer (measured at load 16 on 2 cores: 0.33-0.38 s, ending the run with the
  // stale-sensor or stalled-RTDE fault). Those faults have their own tests (plugins/ur/tests,
  // plugins/qualisys/tests); here the wall-clock limits are 5 s (13x those stalls) so that the
  // loop is what is tested. The programs' watchdog (the file's 0.25 s) runs on the fake arms'
  // ManualClock (BenchRig::arm_clock), which stands still: no stall can fire it.
  for (const std::string& set :
       {std::string("limits.sensor_timeout=5.0"), std::string("sensor.frame_timeout=5.0")})
    args.insert(args.end(), {"--set", set});
  for (std::size_t i = 0; i < rig.arms.size(); ++i)
    args.insert(args.end(), {"--set", "actuators[" + std::to_string(i) + "].stale_timeout=5.0"});
  run.cli = test::runCli(args, 300);
  run.summary = test::readJson(run.out + "/summary.json");
  return run;
}

bool stopped(const FakeUrController& arm) {
  return arm.waitFor([&] { return arm.armStop().has_value(); }, 10.0);
}

TEST(BenchPipeline, MultiPointReachesThePatternThroughQualisysAndTwoUrArms) {
  BenchRig rig(std::string(CONFIG_DIR) + "/multi_point_bench.yaml",
               std::string(FAKES_DIR) + "/bench_tissue_3d.yaml");
  const BenchRun run = runOnBench(rig, "multi_point_bench.yaml", "bench-multi-point");
  ASSERT_EQ(run.cli.status, 0) << run.cli.out << run.cli.err;
  const YAML::Node& s = run.summary;
  EXPECT_EQ(s["stop_reason"].as<std::string>(), "feature_error_below") << run.cli.err;
  const int steps = s["steps"].as<int>();
  std::printf("multi_point_bench: %d steps, %d phantom updates, final loss %g\n", steps,
              rig.tissue->updates(), s["final_loss"].as<double>());
  // Measured 34-36 steps over five runs (the same plant simulated without the hardware path:
  // 35); bound 28-45.
  EXPECT_GE(steps, 28);
  EXPECT_LE(steps, 45);
  // The phantom's true markers (no mocap noise) at the pattern: the stop bound is 0.1 mm on
  // the measured markers (10 um noise); measured worst 9.7e-6 to 2.4e-5 m over five runs,
  // bound 5e-5.
  const std::vector<double> target = asVector(s["target_kappa"]);
  const Vector truth = rig.tissue->trueMarkers();
  ASSERT_EQ(truth.size(), 12);
  double worst = 0.0;
  for (Index i = 0; i < 12; ++i) worst = std::max(worst, std::abs(truth[i] - target[i]));
  std::printf("multi_point_bench: phantom's worst marker coordinate error %.3g m\n", worst);
  EXPECT_LT(worst, 5e-5);
  // Both arms followed, and were stopped by the run's end.
  ASSERT_TRUE(stopped(*rig.arms[0]));
  ASSERT_TRUE(stopped(*rig.arms[1]));
  EXPECT_EQ(rig.arms[0]->armStop()->reason, "stop command");
  EXPECT_EQ(rig.arms[1]->armStop()->reason, "stop command");
}

TEST(BenchPipeline, PretensionStretchesByFifteenPercentThroughQualisysAndTwoUrArms) {
  BenchRig rig(std::string(CONFIG_DIR) + "/pretension_bench.yaml",
               std::string(FAKES_DIR) + "/bench_tissue_2d.yaml");
  const Vector rest = rig.markerRest();
  const BenchRun run = runOnBench(rig, "pretension_bench.yaml", "bench-pretension");
  ASSERT_EQ(run.cli.status, 0) << run.cli.out << run.cli.err;
  const YAML::Node& s = run.summary;
  EXPECT_EQ(s["stop_reason"].as<std::string>(), "feature_error_below") << run.cli.err;
  const int steps = s["steps"].as<int>();
  const Vector truth = rig.tissue->trueMarkers();
  const double d0 = (rest.segment(2, 2) - rest.segment(0, 2)).norm();
  const double d = (truth.segment(2, 2) - truth.segment(0, 2)).norm();
  std::printf("pretension_bench: %d steps, %d phantom updates, true stretch %.5f\n", steps,
              rig.tissue->updates(), d / d0);
  // Measured 110-113 steps over five runs (the same plant simulated without the hardware
  // path: 111); bound 95-135.
  EXPECT_GE(steps, 95);
  EXPECT_LE(steps, 135);
  // x 1.15 of the distance (target latched from the mean of 10 noisy frames): the stop bound
  // 0.1 mm is 0.0054 of the 18.4 mm rest distance; measured 1.15077, bound 0.006.
  EXPECT_NEAR(d / d0, 1.15, 0.006);
  // Both markers on the line through their rest positions (stop bound 0.1 mm + noise).
  const Eigen::Vector2d a = rest.segment(0, 2), u = (rest.segment(2, 2) - a).normalized();
  for (int m = 0; m < 2; ++m) {
    const Eigen::Vector2d r = truth.segment(2 * m, 2) - a;
    EXPECT_LT(std::abs(u.x() * r.y() - u.y() * r.x()), 1.5e-4) << "marker " << m;
  }
  ASSERT_TRUE(stopped(*rig.arms[0]));
  ASSERT_TRUE(stopped(*rig.arms[1]));
}

}  // namespace
}  // namespace softafford::fakes

namespace softafford::fakes {
namespace {

// A wrong calibration is caught before any motion: arm 1's tissue_to_base off by 10 mm puts
// its contact's rest position 10 mm from where its TCP is (rest_tolerance 5 mm): start()
// fails, exit status 3, no arm got a follow command.
TEST(BenchPipeline, AMiscalibratedArmIsRefusedAtStartBeforeAnyMotion) {
  BenchRig rig(std::string(CONFIG_DIR) + "/multi_point_bench.yaml",
               std::string(FAKES_DIR) + "/bench_tissue_3d.yaml");
  std::vector<std::string> args = {"run",
                                   std::string(CONFIG_DIR) + "/multi_point_bench.yaml",
                                   "--realtime",
                                   "--out",
                                   test::freshDir("bench-miscalibrated") + "/run",
                                   "--set",
                                   "actuators[1].tissue_to_base.translation=[0.432, 0.33, 0.30]"};
  for (const std::string& a : rig.loopbackOverrides()) args.push_back(a);
  const test::CliResult r = test::runCli(args, 120);
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("from the contact's rest position"), std::string::npos) << r.err;
  for (const auto& arm : rig.arms)
    for (const InputUpdate& u : arm->updates()) EXPECT_NE(u.mode, 1);
  EXPECT_EQ(rig.tissue->updates(), 0);
}

}  // namespace
}  // namespace softafford::fakes
