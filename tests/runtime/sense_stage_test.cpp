// The sense stage with a scripted sensor: markers held at their last valid position, and the
// sensor-age fault; the target latch (first frame, or the mean of target_frames frames).
#include "sense_stage.hpp"

#include <gtest/gtest.h>

#include <deque>

#include "target_latch.hpp"

namespace softafford::core {
namespace {

/// Returns the scripted frames in turn (nullopt: no frame at that call), then nothing.
class ScriptedSensor final : public SensorSource {
 public:
  void configureMarkers(int, const Vector&) override {}
  std::optional<MarkerFrame> latest(double) override {
    if (script.empty()) return std::nullopt;
    auto next = script.front();
    script.pop_front();
    return next;
  }
  std::deque<std::optional<MarkerFrame>> script;
};

MarkerFrame frame(std::uint64_t counter, double timestamp, Vector positions,
                  std::vector<bool> valid) {
  return {counter, timestamp, std::move(positions), std::move(valid)};
}

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Index>(values.size()));
  Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(SenseStage, HoldsEachMarkersLastValidPositionAndTheRestUntilFirstSeen) {
  ScriptedSensor sensor;
  const Vector rest = vec({0.0, 0.0, 1.0, 1.0});  // 2 markers in 2D
  sensor.script.push_back(frame(0, 0.0, vec({0.1, 0.2, 9e9, 9e9}), {true, false}));
  sensor.script.push_back(frame(1, 0.01, vec({9e9, 9e9, 1.5, 1.6}), {false, true}));
  sensor.script.push_back(std::nullopt);  // no new frame
  SenseStage sense(sensor, rest, 2, 0.5);

  SenseReading r = sense.read(0.0);
  EXPECT_TRUE(r.fault.empty());
  ASSERT_TRUE(r.frame);
  EXPECT_EQ(sense.markers(), vec({0.1, 0.2, 1.0, 1.0}));  // marker 1 unseen: its rest
  EXPECT_EQ(sense.valid(), (std::vector<bool>{true, false}));

  r = sense.read(0.01);
  EXPECT_EQ(sense.markers(), vec({0.1, 0.2, 1.5, 1.6}));  // marker 0 held, never 9e9
  EXPECT_EQ(sense.valid(), (std::vector<bool>{false, true}));

  r = sense.read(0.02);
  EXPECT_FALSE(r.frame);
  EXPECT_TRUE(r.fault.empty());  // 0.01 s old, timeout 0.5 s
  EXPECT_EQ(sense.markers(), vec({0.1, 0.2, 1.5, 1.6}));
}

TEST(SenseStage, AFrameOlderThanTheTimeoutIsAFaultAndNoFrameAtAllIsOne) {
  ScriptedSensor sensor;
  sensor.script.push_back(frame(0, 0.0, vec({0.0, 0.0}), {true}));
  SenseStage sense(sensor, vec({0.0, 0.0}), 2, 0.025);
  EXPECT_TRUE(sense.read(0.0).fault.empty());
  EXPECT_TRUE(sense.read(0.02).fault.empty());   // 0.02 s old
  EXPECT_TRUE(sense.read(0.025).fault.empty());  // exactly the timeout: not older
  const SenseReading stale = sense.read(0.03);   // 0.03 s old
  EXPECT_NE(stale.fault.find("stale: newest frame is 0.030 s old (timeout 0.025 s)"),
            std::string::npos)
      << stale.fault;

  ScriptedSensor silent;  // never a frame
  SenseStage never(silent, vec({0.0, 0.0}), 2, 10.0);
  EXPECT_FALSE(never.read(0.0).fault.empty());
}

TEST(TargetLatch, OneTargetFrameLatchesAtOnceWhateverTheFrame) {
  TargetLatch latch(1);
  const Vector s = vec({0.3, 0.4});
  EXPECT_FALSE(latch.latched());
  const std::optional<Vector> s0 = latch.offer(std::nullopt, s, {false});
  ASSERT_TRUE(s0);
  EXPECT_EQ(*s0, s);
  EXPECT_TRUE(latch.latched());
}

TEST(TargetLatch, AveragesTheFirstNNewFramesWithEveryMarkerValid) {
  TargetLatch latch(3);
  EXPECT_FALSE(latch.offer(std::nullopt, vec({5.0}), {true}));                         // no frame
  EXPECT_FALSE(latch.offer(frame(7, 0.0, vec({1.0}), {true}), vec({1.0}), {true}));    // 1 of 3
  EXPECT_FALSE(latch.offer(frame(7, 0.0, vec({1.0}), {true}), vec({1.0}), {true}));    // same frame
  EXPECT_FALSE(latch.offer(frame(8, 0.0, vec({9.0}), {false}), vec({9.0}), {false}));  // invalid
  EXPECT_EQ(latch.notLatchedFault(),
            "targets not latched: 1 of 3 target_frames with every marker valid within max_steps");
  EXPECT_FALSE(latch.offer(frame(9, 0.0, vec({2.0}), {true}), vec({2.0}), {true}));  // 2 of 3
  EXPECT_FALSE(latch.latched());
  const std::optional<Vector> s0 =
      latch.offer(frame(10, 0.0, vec({6.0}), {true}), vec({6.0}), {true});
  ASSERT_TRUE(s0);
  EXPECT_DOUBLE_EQ((*s0)[0], 3.0);  // (1 + 2 + 6) / 3; the repeated and invalid ones left out
  EXPECT_TRUE(latch.latched());
}

}  // namespace
}  // namespace softafford::core
