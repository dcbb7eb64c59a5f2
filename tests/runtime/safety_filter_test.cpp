// Unit tests of the core safety filter.
#include "safety_filter.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace softafford::core {
namespace {

TEST(SafetyFilterUnit, ClampsEachContactKeepingDirection) {
  SafetyFilter filter(3, 2, 0.01);
  Vector action(6);
  action << 0.03, 0.04, 0.0, 0.001, 0.0, 0.0;
  const SafetyVerdict verdict = filter.apply(action);
  EXPECT_TRUE(verdict.ok);
  EXPECT_EQ(verdict.clamped_contacts, 1);
  EXPECT_NEAR(action[0], 0.006, 1e-15);
  EXPECT_NEAR(action[1], 0.008, 1e-15);
  EXPECT_DOUBLE_EQ(action[3], 0.001);
}

TEST(SafetyFilterUnit, RejectsNonFiniteAndWrongSize) {
  SafetyFilter filter(2, 1, 0.01);
  Vector nan(2);
  nan << std::numeric_limits<double>::quiet_NaN(), 0.0;
  EXPECT_FALSE(filter.apply(nan).ok);
  Vector inf(2);
  inf << std::numeric_limits<double>::infinity(), 0.0;
  EXPECT_FALSE(filter.apply(inf).ok);
  Vector wrong(3);
  wrong.setZero();
  EXPECT_FALSE(filter.apply(wrong).ok);
}

TEST(SafetyFilterUnit, SensorAge) {
  EXPECT_TRUE(SafetyFilter::checkSensorAge(1.0, 0.9, 0.2).ok);
  EXPECT_FALSE(SafetyFilter::checkSensorAge(1.0, 0.7, 0.2).ok);
  EXPECT_FALSE(SafetyFilter::checkSensorAge(0.0, -std::numeric_limits<double>::infinity(), 0.2).ok);
}

}  // namespace
}  // namespace softafford::core
