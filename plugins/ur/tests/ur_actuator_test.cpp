// The ur driver against the fake UR controller on 127.0.0.1 (fake_ur_controller.*): the command
// stream in the base frame, limits, the watchdog, safety stops, lost and broken streams,
// stop() from another thread. Every wait is bounded; no duration is asserted. The fake arm's
// clock is a ManualClock the tests advance (one control period per command), so the
// program's watchdog fires only where a test lets W pass; the driver's own limits on the wall
// clock are far above what a loaded machine stalls a thread for (makeArm).
#include <gtest/gtest.h>

#include <thread>

#include "fake_ur_controller.hpp"
#include "softafford/config_error.hpp"
#include "ur_actuator.hpp"
#include "ur_test_config.hpp"

namespace softafford::ur {
namespace {

using fakes::FakeUrController;
using fakes::FakeUrOptions;
using fakes::ManualClock;

constexpr double kDt = 0.01;  // the control period of makeArm's context

// The contact's rest position: tissue (0, 0.05) (2D, plane z = 0) = base (0.45, -0.2, 0.3).
const std::array<double, 6> kRestPose = {0.45, -0.2, 0.3, 0.0, 3.14159, 0.0};

Vector rest2d() {
  Vector v(2);
  v << 0.0, 0.05;
  return v;
}
Vector disp(double u, double v) {
  Vector d(2);
  d << u, v;
  return d;
}

FakeUrOptions atRest(const ManualClock& clock) {
  FakeUrOptions o;
  o.initial_pose = kRestPose;
  o.clock = &clock;
  return o;
}

/// The driver's wall-clock limits: stale_timeout at its maximum (5 s) and connect_timeout 10 s
/// (each handshake reply, the first state, the program's start), against stalls of 0.33-0.38 s
/// measured at load 16 on 2 cores (tests/fakes/bench_pipeline_test.cpp).
std::unique_ptr<UrActuator> makeArm(const FakeUrController& fake, double stale_timeout = 5.0) {
  const std::string yaml = "host: 127.0.0.1\nrtde_port: " + std::to_string(fake.rtdePort()) +
                           "\nscript_port: " + std::to_string(fake.scriptPort()) +
                           "\nfrequency: 500\nconnect_timeout: 10\nwatchdog: 0.2\n" +
                           "stale_timeout: " + std::to_string(stale_timeout) + "\n" +
                           test::kTransformYaml;
  PluginContext context;
  context.dt = kDt;
  auto arm = std::make_unique<UrActuator>(test::urSection(yaml), context);
  arm->configureContacts(2, rest2d());
  return arm;
}

/// Waits until the fake has the update with heartbeat `beat`.
bool waitForBeat(const FakeUrController& fake, std::int64_t beat) {
  return fake.waitFor(
      [&] {
        const auto u = fake.updates();
        return !u.empty() && u.back().heartbeat >= beat;
      },
      10.0);
}

/// One control period on the arm clock, then the command (as the run loop paces them).
ActuatorStatus step(UrActuator& arm, ManualClock& clock, double u, double v) {
  clock.advance(kDt);
  return arm.command(disp(u, v));
}

bool waitForFault(const UrActuator& arm, const std::string& text) {
  for (int i = 0; i < 10000; ++i) {
    const ActuatorStatus s = arm.status();
    if (!s.ok) return s.fault.find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(UrDriver, CommandsReachTheFakeArmInItsBaseFrame) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake);
  arm->start();
  ASSERT_EQ(fake.scripts().size(), 1u);
  ASSERT_TRUE(fake.watchdogSeconds());
  EXPECT_NEAR(*fake.watchdogSeconds(), 0.2, 1e-9);  // the program armed the configured watchdog
  EXPECT_NEAR(fake.stateRateHz(), 500.0, 1e-12);
  // Five steps of tissue (0.4, 0.2) mm: base R (0.4, 0.2, 0) mm = (-0.2, 0.4, 0) mm each.
  for (int k = 0; k < 5; ++k) {
    const ActuatorStatus s = step(*arm, clock, 0.0004, 0.0002);
    ASSERT_TRUE(s.ok) << s.fault;
  }
  ASSERT_TRUE(waitForBeat(fake, 6));  // 1 hold + 5 follow updates
  const auto updates = fake.updates();
  ASSERT_EQ(updates.size(), 6u);
  EXPECT_EQ(updates[0].mode, 0);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_EQ(updates[k].mode, 1);
    EXPECT_NEAR(updates[k].target[0], 0.45 - 0.0002 * k, 1e-15);
    EXPECT_NEAR(updates[k].target[1], -0.2 + 0.0004 * k, 1e-15);
    EXPECT_NEAR(updates[k].target[2], 0.3, 1e-15);
    EXPECT_NEAR(updates[k].target[4], 3.14159, 1e-15);  // orientation held
  }
  const auto pose = fake.pose();
  EXPECT_NEAR(pose[0], 0.449, 1e-12);
  EXPECT_NEAR(pose[1], -0.198, 1e-12);
  // The tool position read back over RTDE, in the tissue frame: (0.002, 0.051).
  ASSERT_TRUE(
      fake.waitFor([&] { return std::abs(arm->toolPositions()[0] - 0.002) < 1e-12; }, 10.0));
  EXPECT_NEAR(arm->toolPositions()[1], 0.051, 1e-12);
  EXPECT_TRUE(arm->status().ok);
  EXPECT_FALSE(fake.armStop());
}

TEST(UrDriver, ACommandOutsideTheLimitsIsRefusedAndStopsTheArm) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake);
  arm->start();
  ASSERT_TRUE(arm->command(disp(0.0005, 0.0)).ok);
  const ActuatorStatus s = arm->command(disp(0.0015, 0.0));  // 1.5 mm > max_step 1 mm
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.fault.find("refused command: step of 0.0015 m exceeds max_step 0.001 m"),
            std::string::npos)
      << s.fault;
  ASSERT_TRUE(waitForBeat(fake, 3));
  const auto updates = fake.updates();
  ASSERT_EQ(updates.size(), 3u);
  EXPECT_EQ(updates[2].mode, 2);                            // stop, not a move
  EXPECT_NEAR(updates[2].target[1], -0.2 + 0.0005, 1e-15);  // the last accepted target
  ASSERT_TRUE(fake.armStop());
  EXPECT_EQ(fake.armStop()->reason, "stop command");
  EXPECT_FALSE(arm->command(disp(0.0001, 0.0)).ok);  // refused for good
  EXPECT_FALSE(arm->status().ok);
  EXPECT_EQ(fake.updates().size(), 3u);
}

TEST(UrDriver, TheWorkspaceBoxRefusesATargetOutsideIt) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake);
  arm->start();
  // Tissue +v is base -x; the box starts at x = 0.3, 0.15 m away: 150 steps of 1 mm pass
  // the speed limit (0.1 m/s) but the 151st leaves the box.
  int accepted = 0;
  ActuatorStatus s;
  for (int k = 0; k < 200 && (s = step(*arm, clock, 0.0, 0.0009)).ok; ++k) ++accepted;
  EXPECT_EQ(accepted, 166);  // 0.45 - 166 * 0.0009 = 0.3006; the next is 0.2997 < 0.3
  EXPECT_NE(s.fault.find("outside the workspace box"), std::string::npos) << s.fault;
}

TEST(UrDriver, TheWatchdogStopsTheArmWhenCommandsStop) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake);
  arm->start();
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(step(*arm, clock, 0.0002, 0.0).ok);
  ASSERT_TRUE(waitForBeat(fake, 4));
  const double last_command = fake.updates().back().time;
  EXPECT_NEAR(last_command, 3 * kDt, 1e-15);  // the arm clock moved with the commands only
  // No more commands. Just short of W (0.2 s, from the uploaded program) the arm still
  // follows (a negative control for the rule below) ...
  clock.advance(0.19);
  ASSERT_TRUE(fake.waitForArmStep(10.0));
  EXPECT_FALSE(fake.armStop());
  // ... just past it the fake's rule (the program's watchdog) stops the arm.
  clock.advance(0.02);
  ASSERT_TRUE(fake.waitFor([&] { return fake.armStop().has_value(); }, 10.0));
  const fakes::ArmStop stop = *fake.armStop();
  EXPECT_EQ(stop.reason, "watchdog");
  EXPECT_DOUBLE_EQ(stop.last_update_time, last_command);       // the last command's heartbeat
  EXPECT_NEAR(stop.time - last_command, 0.2, 1e-9);            // W from the uploaded program
  EXPECT_NEAR(stop.detected_time - last_command, 0.21, 1e-9);  // noticed at the clock's time
  EXPECT_NEAR(fake.pose()[1], -0.2 + 0.0006, 1e-15);           // stopped where it was sent
  // The driver sees the program end: a fault, and no command moves the arm again.
  EXPECT_TRUE(waitForFault(*arm, "URScript program is not running"));
  EXPECT_FALSE(arm->command(disp(0.0002, 0.0)).ok);
  EXPECT_NEAR(fake.pose()[1], -0.2 + 0.0006, 1e-15);
}

TEST(UrDriver, AProtectiveStopIsAFaultAndNothingMoreIsSent) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake);
  arm->start();
  ASSERT_TRUE(arm->command(disp(0.0002, 0.0)).ok);
  fake.protectiveStop();
  EXPECT_TRUE(waitForFault(*arm, "protective stop"));
  const std::size_t sent = fake.updates().size();
  const ActuatorStatus s = arm->command(disp(0.0002, 0.0));
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.fault.find("protective stop (safety_status_bits 0x4)"), std::string::npos) << s.fault;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(fake.updates().size(), sent);
}

TEST(UrDriver, ALostConnectionIsAFault) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake);
  arm->start();
  fake.disconnect();
  EXPECT_TRUE(waitForFault(*arm, "RTDE connection lost"));
  EXPECT_FALSE(arm->command(disp(0.0002, 0.0)).ok);
}

TEST(UrDriver, AStalledStreamIsAFault) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake, 2.0);  // 2 s: fires within the wait, 5x the stalls at load 16
  arm->start();
  ASSERT_TRUE(arm->command(disp(0.0002, 0.0)).ok);
  fake.stall(true);
  EXPECT_TRUE(waitForFault(*arm, "RTDE stream stalled: no valid state for"));
  EXPECT_FALSE(arm->command(disp(0.0002, 0.0)).ok);
}

TEST(UrDriver, MalformedPackagesAreRejectedAndABrokenHeaderEndsTheStream) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake);
  arm->start();
  // A data package one byte short, one a byte too long, a text message whose length
  // overruns its body: each rejected (logged), the stream goes on.
  Bytes short_data(3 + 72, 0), long_data(3 + 74, 0);
  short_data[1] = 75, short_data[2] = 'U', short_data[3] = 1;
  long_data[1] = 77, long_data[2] = 'U', long_data[3] = 1;
  fake.injectRaw(short_data);
  fake.injectRaw(long_data);
  fake.injectRaw(Bytes{0, 7, 'M', 200, 'a', 'b', 'c'});
  ASSERT_TRUE(fake.waitFor([&] { return arm->rejectedPackets() >= 3; }, 10.0));
  EXPECT_EQ(arm->rejectedPackets(), 3u);
  const int sent = fake.stateSent();
  ASSERT_TRUE(fake.waitFor([&] { return fake.stateSent() > sent + 5; }, 10.0));
  EXPECT_TRUE(arm->status().ok) << arm->status().fault;
  EXPECT_TRUE(arm->command(disp(0.0002, 0.0)).ok);
  // An oversized header (60000 bytes > the 8192 limit): the stream is broken.
  fake.injectRaw(Bytes{0xea, 0x60, 'U'});
  EXPECT_TRUE(waitForFault(*arm, "malformed RTDE stream: oversized RTDE packet: 60000 bytes"));
}

TEST(UrDriver, StopFromAnotherThreadStopsTheArmForGood) {
  ManualClock clock;
  FakeUrController fake(atRest(clock));
  auto arm = makeArm(fake);
  arm->start();
  ASSERT_TRUE(arm->command(disp(0.0002, 0.0)).ok);
  std::thread([&] { arm->stop(); }).join();
  ASSERT_TRUE(fake.waitFor([&] { return fake.armStop().has_value(); }, 10.0));
  EXPECT_EQ(fake.armStop()->reason, "stop command");
  EXPECT_FALSE(arm->command(disp(0.0002, 0.0)).ok);
  EXPECT_NEAR(fake.pose()[1], -0.2 + 0.0002, 1e-15);
  arm->stop();  // repeatable
}

TEST(UrDriver, StartRefusesAnArmAwayFromItsContact) {
  ManualClock clock;
  FakeUrOptions o = atRest(clock);
  o.initial_pose[2] += 0.01;  // 1 cm above where the config puts the contact
  FakeUrController fake(o);
  auto arm = makeArm(fake);
  try {
    arm->start();
    FAIL() << "started";
  } catch (const RuntimeFault& e) {
    EXPECT_NE(std::string(e.what()).find("the TCP is 0.01 m from the contact's rest position"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fake.scripts().empty());  // no program was sent
}

TEST(UrDriver, StartFailsWhenTheControllerRefusesProtocolV2) {
  ManualClock clock;
  FakeUrOptions o = atRest(clock);
  o.accept_v2 = false;
  FakeUrController fake(o);
  auto arm = makeArm(fake);
  try {
    arm->start();
    FAIL() << "started";
  } catch (const RuntimeFault& e) {
    EXPECT_NE(std::string(e.what()).find("refuses RTDE protocol version 2"), std::string::npos)
        << e.what();
  }
}

TEST(UrDriver, StartFailsWhenNothingListens) {
  int port = 0;
  {
    ManualClock clock;
    FakeUrController gone(atRest(clock));
    port = gone.rtdePort();
  }
  const std::string yaml = "host: 127.0.0.1\nrtde_port: " + std::to_string(port) +
                           "\nconnect_timeout: 1.0\n" + test::kTransformYaml;
  UrActuator lonely(test::urSection(yaml), PluginContext{});
  lonely.configureContacts(2, rest2d());
  EXPECT_THROW(lonely.start(), RuntimeFault);
}

}  // namespace
}  // namespace softafford::ur
