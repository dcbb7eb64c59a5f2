// Unit tests of the core safety filter.
#include "safety_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

TEST(SafetyFilterUnit, AnActionAControllerScaledToTheLimitIsNotCountedOnePercentOverIs) {
  // A controller that saturates scales a_c *= limit / |a_c| (jacobian_transpose does): in
  // floating point |a_c| then lands an ulp above the limit for some directions. Those are
  // rounding, not clamps. The directions below include such ones (asserted, so that the
  // check cannot pass vacuously: measured 56 of 400 directions land above the limit).
  const double limit = 2e-4;
  SafetyFilter filter(2, 1, limit);
  int above_by_rounding = 0;
  for (int k = 0; k < 400; ++k) {
    Vector action(2);
    action << std::cos(0.0157 * k) * (1.0 + k), std::sin(0.0157 * k) * (3.0 + 0.5 * k);
    action *= limit / action.norm();
    if (action.norm() > limit) ++above_by_rounding;
    const Vector before = action;
    const SafetyVerdict verdict = filter.apply(action);
    EXPECT_TRUE(verdict.ok);
    EXPECT_EQ(verdict.clamped_contacts, 0) << "direction " << k;
    EXPECT_NEAR(action.norm(), limit, 1e-18);
    EXPECT_NEAR((action - before).norm(), 0.0, 1e-18);
  }
  EXPECT_GT(above_by_rounding, 0);
  // 1 % over the limit is a real clamp: counted, and scaled back to the limit.
  Vector over(2);
  over << 0.6, 0.8;
  over *= 1.01 * limit;
  const SafetyVerdict verdict = filter.apply(over);
  EXPECT_EQ(verdict.clamped_contacts, 1);
  EXPECT_NEAR(over.norm(), limit, 1e-18);
  EXPECT_NEAR(over[0], 0.6 * limit, 1e-18);
}

TEST(SafetyFilterUnit, SensorAge) {
  EXPECT_TRUE(SafetyFilter::checkSensorAge(1.0, 0.9, 0.2).ok);
  EXPECT_FALSE(SafetyFilter::checkSensorAge(1.0, 0.7, 0.2).ok);
  EXPECT_FALSE(SafetyFilter::checkSensorAge(0.0, -std::numeric_limits<double>::infinity(), 0.2).ok);
}

}  // namespace
}  // namespace softafford::core
