// The `target_frames` key: the targets are latched from the mean of the first N new frames
// with every marker valid (default 1: the first frame). test_sensor offsets every marker's x
// by +a on even frames and -a on odd ones; test_feature's target is s0 + (0.01, 0).
// (summary.json holds about 10 significant digits: tolerance 1e-10 m, a = 1e-3 m.)
#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace softafford {
namespace {

constexpr double kA = 0.001, kX0 = 0.05, kOffset = 0.01;  // toy_bench's marker 0 at x = 0.05

struct Outcome {
  int status;
  YAML::Node summary;
  std::string err;
};

Outcome run(const std::string& name, int frames, int drop_every) {
  const std::string dir = test::freshDir(name);
  const test::CliResult r = test::runCli({"run", std::string(TEST_CONFIG_DIR) + "/toy_bench.yaml",
                                          "--out", dir, "--plugin-path", TEST_PLUGIN_DIR, "--set",
                                          "target_frames=" + std::to_string(frames), "--set",
                                          "sensor.alternate=" + std::to_string(kA), "--set",
                                          "sensor.drop_every=" + std::to_string(drop_every)});
  return {r.status, test::readJson(dir + "/summary.json"), r.err};
}

double target0(const Outcome& o) {
  return o.summary["target_kappa"][0].as<double>();
}

TEST(TargetFrames, OneFrameLatchesTheFirstNoisyFrame) {
  const Outcome o = run("tf1", 1, 0);
  ASSERT_EQ(o.status, 1) << o.err;  // toy_bench ends at max_steps
  EXPECT_NEAR(target0(o), kX0 + kA + kOffset, 1e-10);
  EXPECT_EQ(o.summary["steps"].as<int>(), 5);
}

TEST(TargetFrames, TheMeanOfTwoAndThreeFrames) {
  const Outcome two = run("tf2", 2, 0);
  ASSERT_EQ(two.status, 1) << two.err;
  EXPECT_NEAR(target0(two), kX0 + kOffset, 1e-10);  // +a and -a cancel
  EXPECT_EQ(two.summary["steps"].as<int>(), 4);     // one step spent collecting, no action
  const Outcome three = run("tf3", 3, 0);
  ASSERT_EQ(three.status, 1) << three.err;
  EXPECT_NEAR(target0(three), kX0 + kA / 3 + kOffset, 1e-10);
  EXPECT_EQ(three.summary["steps"].as<int>(), 3);
}

TEST(TargetFrames, FramesWithAnInvalidMarkerAreNotCounted) {
  // drop_every 2: odd frames (the -a ones) have marker 0 invalid, so frames 0 and 2 count.
  const Outcome o = run("tf_drop", 2, 2);
  ASSERT_EQ(o.status, 1) << o.err;
  EXPECT_NEAR(target0(o), kX0 + kA + kOffset, 1e-10);
}

TEST(TargetFrames, NotEnoughFramesWithinMaxStepsIsAFault) {
  const Outcome o = run("tf_never", 10, 0);
  EXPECT_EQ(o.status, 3) << o.err;
  EXPECT_NE(o.summary["stop_reason"].as<std::string>().find(
                "targets not latched: 6 of 10 target_frames with every marker valid"),
            std::string::npos)
      << o.summary["stop_reason"].as<std::string>();
}

}  // namespace
}  // namespace softafford
