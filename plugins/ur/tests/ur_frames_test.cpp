// The ur driver's pure parts: frames (tissue -> base, the 2D plane), the motion limits, the
// safety decoding, the URScript program, and configuration errors.
#include <gtest/gtest.h>

#include "arm_frame.hpp"
#include "arm_safety.hpp"
#include "follower_program.hpp"
#include "motion_limits.hpp"
#include "softafford/plugin_context.hpp"
#include "ur_actuator.hpp"
#include "ur_test_config.hpp"

namespace softafford::ur {
namespace {

Eigen::Matrix3d rz90() {
  Eigen::Matrix3d r;
  r << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return r;
}

Vector vec(std::initializer_list<double> xs) {
  Vector v(xs.size());
  int i = 0;
  for (double x : xs) v[i++] = x;
  return v;
}

TEST(ArmFrame, ThreeDimensionalPointsAndDisplacements) {
  const ArmFrame f(rz90(), {0.5, -0.2, 0.3}, 3, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  // R (0.1, 0.02, 0.05) = (-0.02, 0.1, 0.05); + t.
  const Eigen::Vector3d b = f.pointToBase(vec({0.1, 0.02, 0.05}));
  EXPECT_NEAR(b.x(), 0.48, 1e-15);
  EXPECT_NEAR(b.y(), -0.1, 1e-15);
  EXPECT_NEAR(b.z(), 0.35, 1e-15);
  const Eigen::Vector3d d = f.displacementToBase(vec({0.001, 0.0, -0.002}));
  EXPECT_NEAR(d.x(), 0.0, 1e-18);
  EXPECT_NEAR(d.y(), 0.001, 1e-18);
  EXPECT_NEAR(d.z(), -0.002, 1e-18);
  const Vector back = f.pointFromBase(b);
  EXPECT_NEAR(back[0], 0.1, 1e-15);
  EXPECT_NEAR(back[1], 0.02, 1e-15);
  EXPECT_NEAR(back[2], 0.05, 1e-15);
}

TEST(ArmFrame, TwoDimensionalPointsLieInTheConfiguredPlane) {
  // The x-z plane through (0, 0.02, 0): (u, v) -> tissue (u, 0.02, v).
  const ArmFrame f(rz90(), {0.5, -0.2, 0.3}, 2, {0, 0.02, 0}, {1, 0, 0}, {0, 0, 1});
  const Eigen::Vector3d b = f.pointToBase(vec({0.1, 0.05}));
  EXPECT_NEAR(b.x(), 0.48, 1e-15);
  EXPECT_NEAR(b.y(), -0.1, 1e-15);
  EXPECT_NEAR(b.z(), 0.35, 1e-15);
  const Eigen::Vector3d d = f.displacementToBase(vec({0.0, 0.001}));  // along tissue z
  EXPECT_NEAR(d.z(), 0.001, 1e-18);
  EXPECT_NEAR(d.head<2>().norm(), 0.0, 1e-18);
  // Off-plane base points are projected: 1 cm along the plane normal (tissue y = base -x).
  const Vector back = f.pointFromBase(b + Eigen::Vector3d(-0.01, 0, 0));
  EXPECT_NEAR(back[0], 0.1, 1e-15);
  EXPECT_NEAR(back[1], 0.05, 1e-15);
}

TEST(MotionLimits, EachLimitRefusesAndNamesItself) {
  MotionLimits l;
  l.max_step = 0.001, l.max_speed = 0.05, l.max_acceleration = 5.0;
  l.box_min = {0, 0, 0}, l.box_max = {1, 1, 1};
  const Eigen::Vector3d from(0.5, 0.5, 0.5), zero = Eigen::Vector3d::Zero();
  const double dt = 0.01;
  // 0.4 mm in 10 ms: 0.04 m/s, 4 m/s^2 from rest: inside every limit.
  EXPECT_FALSE(checkMotion(l, from, from + Eigen::Vector3d(0.0004, 0, 0), zero, dt));
  auto why = checkMotion(l, from, from + Eigen::Vector3d(0.0011, 0, 0), zero, dt);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("max_step"), std::string::npos) << *why;
  why = checkMotion(l, from, from + Eigen::Vector3d(0.0006, 0, 0), zero, dt);  // 0.06 m/s
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("max_speed"), std::string::npos) << *why;
  // Reversing 0.04 m/s to -0.04 m/s in one step: 8 m/s^2 > 5.
  why = checkMotion(l, from, from - Eigen::Vector3d(0.0004, 0, 0), Eigen::Vector3d(0.04, 0, 0), dt);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("acceleration 8 m/s^2"), std::string::npos) << *why;
  const Eigen::Vector3d edge(0.9996, 0.5, 0.5);
  why = checkMotion(l, edge, edge + Eigen::Vector3d(0.0004, 0, 0), Eigen::Vector3d(0.04, 0, 0), dt);
  EXPECT_FALSE(why);  // 1.0000 is on the box
  why = checkMotion(l, edge, edge + Eigen::Vector3d(0.0005, 0, 0), Eigen::Vector3d(0.04, 0, 0), dt);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("outside the workspace box"), std::string::npos) << *why;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(checkMotion(l, from, Eigen::Vector3d(nan, 0.5, 0.5), zero, dt));
}

TEST(ArmSafety, StopsAndFaultsAreFaultsNormalAndReducedAreNot) {
  EXPECT_FALSE(safetyFault(1, 1u));
  EXPECT_FALSE(safetyFault(2, 1u << 1));
  ASSERT_TRUE(safetyFault(3, 1u << 2));
  EXPECT_NE(safetyFault(3, 1u << 2)->find("protective stop"), std::string::npos);
  EXPECT_NE(safetyFault(3, 0)->find("PROTECTIVE_STOP"), std::string::npos);
  EXPECT_NE(safetyFault(7, 1u << 6)->find("robot emergency stop"), std::string::npos);
  EXPECT_NE(safetyFault(1, 1u << 7)->find("emergency stop"), std::string::npos);
  EXPECT_NE(safetyFault(5, 0)->find("SAFEGUARD_STOP"), std::string::npos);
  EXPECT_NE(safetyFault(99, 0)->find("safety mode 99"), std::string::npos);
  EXPECT_EQ(robotModeName(3), "robot mode 3 (POWER_OFF)");
}

TEST(FollowerProgram, ArmsTheWatchdogAndStopsByItself) {
  FollowerProgramOptions o;
  o.watchdog_s = 0.05;
  const std::string s = followerProgram(o);
  EXPECT_EQ(s.back(), '\n');
  EXPECT_NE(s.find("rtde_set_watchdog(\"input_int_register_24\", 20.000000, \"stop\")"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("unchanged > watchdog_s"), std::string::npos);
  EXPECT_NE(s.find("stopl(stop_a)"), std::string::npos);
  EXPECT_NE(s.find("read_input_float_register(29)"), std::string::npos);
  // The watchdog is armed only after the first follow command (mode 1).
  EXPECT_LT(s.find("== 0:"), s.find("rtde_set_watchdog"));
  // Balanced blocks: every def/while/if opens one `end`.
  auto count = [&](const std::string& w) {
    int n = 0;
    for (std::size_t at = s.find(w); at != std::string::npos; at = s.find(w, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("def ") + count("while ") + count(" if "), count("end\n"));
}

TEST(UrConfig, ImproperRotationIsALocatedConfigError) {
  const std::string yaml = std::string("host: 127.0.0.1\n") +
                           "tissue_to_base: {rotation: [1, 0, 0, 0, 1, 0, 0, 0, -1], "
                           "translation: [0, 0, 0]}\n"
                           "limits: {workspace_min: [-1, -1, -1], workspace_max: [1, 1, 1]}\n";
  const Value section = test::urSection(yaml);
  try {
    UrActuator arm(section, PluginContext{});
    FAIL() << "accepted a reflection";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("det R = -1"), std::string::npos) << e.what();
  }
}

TEST(UrConfig, OneArmDrivesOneContactAndItsRestMustBeInTheBox) {
  const Value section = test::urSection(std::string("host: 127.0.0.1\n") + test::kTransformYaml);
  UrActuator arm(section, PluginContext{});
  EXPECT_THROW(arm.configureContacts(2, vec({0.0, 0.05, 0.1, 0.05})), ConfigError);
  // Tissue (0, 0.05) -> base (0.45, -0.2, 0.3): inside the box.
  EXPECT_NO_THROW(arm.configureContacts(2, vec({0.0, 0.05})));
  // Tissue (0, 0.3) -> base (0.2, ...): outside workspace x >= 0.3.
  EXPECT_THROW(arm.configureContacts(2, vec({0.0, 0.3})), ConfigError);
  EXPECT_THROW(test::urSection(test::kTransformYaml), ConfigError);  // host is required
}

}  // namespace
}  // namespace softafford::ur
