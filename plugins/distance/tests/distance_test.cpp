// The `distance` feature: values, analytic Jacobians vs finite differences, targets, the
// pre-tension line deviation, degenerate input and configuration errors.
#include <gtest/gtest.h>

#include <cstdio>

#include "distance_feature.hpp"
#include "feature_test_util.hpp"
#include "softafford/testing/jacobian_check.hpp"

namespace softafford::test {
namespace {

using distance::DistanceFeature;
using distance::distanceSchema;

DistanceFeature makeDistance(Value::MapEntries entries, int d, int e, int index = 0) {
  DistanceFeature f(featureSection(*distanceSchema(), std::move(entries), index),
                    contextFor("distance"));
  f.configure(d, e);
  return f;
}

TEST(Distance, ValueOfThreeFourFive) {
  auto f = makeDistance({{"markers", Value::integers({2, 0})}}, 2, 3);
  Vector s(6);
  s << 1.0, 2.0, 9.0, 9.0, 4.0, 6.0;  // marker 0 (1, 2), marker 2 (4, 6): distance 5
  ASSERT_EQ(f.size(), 1);
  EXPECT_NEAR(f.value(s)[0], 5.0, 1e-15);
  const Matrix J = f.jacobian(s);
  // s1 = marker 2, s2 = marker 0: d/d(marker 0) = (s2 - s1)/5 = (-0.6, -0.8).
  EXPECT_NEAR(J(0, 0), -0.6, 1e-15);
  EXPECT_NEAR(J(0, 1), -0.8, 1e-15);
  EXPECT_EQ(J(0, 2), 0.0);  // marker 1 unused
  EXPECT_EQ(J(0, 3), 0.0);
  EXPECT_NEAR(J(0, 4), 0.6, 1e-15);
  EXPECT_NEAR(J(0, 5), 0.8, 1e-15);
}

TEST(Distance, JacobianMatchesFiniteDifferences) {
  for (int d : {2, 3}) {
    for (bool line : {false, true}) {
      std::mt19937 rng(100 + d + (line ? 10 : 0));
      double worst = 0.0;
      for (int trial = 0; trial < 50; ++trial) {
        auto f = makeDistance(
            {{"markers", Value::integers({3, 1})}, {"line_deviation", Value::boolean(line)}}, d, 4);
        const Vector s0 = randomMarkers(rng, d, 4);
        f.setReference(s0);  // the initial line
        const Vector s = s0 + 0.3 * randomMarkers(rng, d, 4);
        const auto check = testing::checkFeatureJacobian(f, s);
        EXPECT_LE(check.max_relative_error, 1e-7) << check.describe();
        worst = std::max(worst, check.max_relative_error);
      }
      std::printf("[ jacobian ] distance %dD line_deviation=%d: max rel err %.2e (50 configs)\n", d,
                  line, worst);
    }
  }
}

TEST(Distance, TargetFromFactorOrAbsolute) {
  Vector s0(4);
  s0 << 0.0, 0.0, 0.03, 0.04;  // distance 0.05 m
  auto factor = makeDistance({{"target_factor", Value::real(1.15)}}, 2, 2);
  EXPECT_NEAR(targetAt(factor, s0)[0], 0.0575, 1e-15);
  auto absolute = makeDistance({{"target", Value::real(0.07)}}, 2, 2);
  EXPECT_NEAR(targetAt(absolute, s0)[0], 0.07, 1e-15);
  auto hold = makeDistance({}, 2, 2);
  EXPECT_NEAR(targetAt(hold, s0)[0], 0.05, 1e-15);
}

TEST(Distance, LineDeviation2DIsSignedDistanceToInitialLine) {
  auto f = makeDistance(
      {{"line_deviation", Value::boolean(true)}, {"target_factor", Value::real(1.1)}}, 2, 2);
  Vector s0(4);
  s0 << 0.01, 0.02, 0.05, 0.02;  // horizontal line y = 0.02
  const Vector target = targetAt(f, s0);
  ASSERT_EQ(f.size(), 3);
  EXPECT_NEAR(target[0], 0.044, 1e-15);
  EXPECT_EQ(target[1], 0.0);
  EXPECT_EQ(target[2], 0.0);
  EXPECT_NEAR(f.value(s0).tail(2).norm(), 0.0, 1e-18);
  Vector s = s0;
  s[1] += 0.003;  // marker 0 moves up 3 mm: normal (0, 1) -> +0.003
  s[3] -= 0.002;  // marker 1 moves down 2 mm -> -0.002
  s[2] += 0.01;   // along the line: no deviation
  const Vector kappa = f.value(s);
  EXPECT_NEAR(kappa[1], 0.003, 1e-15);
  EXPECT_NEAR(kappa[2], -0.002, 1e-15);
  EXPECT_EQ(f.componentNames(), (std::vector<std::string>{"distance", "dev0", "dev1"}));
}

TEST(Distance, LineDeviation3DSquaresSumToSquaredDistanceFromLine) {
  std::mt19937 rng(7);
  auto f = makeDistance({{"line_deviation", Value::boolean(true)}}, 3, 2);
  ASSERT_EQ(f.size(), 5);
  const Vector s0 = randomMarkers(rng, 3, 2);
  f.setReference(s0);
  const Vector3 p0 = s0.head<3>(), direction = (s0.tail<3>() - p0).normalized();
  for (int trial = 0; trial < 20; ++trial) {
    const Vector s = s0 + 0.2 * randomMarkers(rng, 3, 2);
    const Vector kappa = f.value(s);
    for (int m = 0; m < 2; ++m) {
      const Vector3 offset = s.segment<3>(3 * m) - p0;
      const double to_line = (offset - offset.dot(direction) * direction).norm();
      EXPECT_NEAR(kappa.segment(1 + 2 * m, 2).norm(), to_line, 1e-15);
    }
  }
  // Smooth at the target: the Jacobian on the line itself is finite and exact.
  const auto check = testing::checkFeatureJacobian(f, s0);
  EXPECT_LE(check.max_relative_error, 1e-7) << check.describe();
}

TEST(Distance, WeightsSingleFullAndLineWeight) {
  auto single = makeDistance({{"weights", Value::real(2.0)},
                              {"line_deviation", Value::boolean(true)},
                              {"line_weight", Value::real(50.0)}},
                             3, 2);
  EXPECT_EQ(single.weights(), (Vector(5) << 2.0, 50.0, 50.0, 50.0, 50.0).finished());
  auto full = makeDistance(
      {{"weights", Value::reals({1, 2, 3})}, {"line_deviation", Value::boolean(true)}}, 2, 2);
  EXPECT_EQ(full.weights(), Vector3(1, 2, 3));
  const std::string message = configErrorOf([] {
    makeDistance({{"weights", Value::reals({1, 2}, at(31, 16))}}, 2, 2, 3);
  });
  EXPECT_NE(message.find("pipeline.yaml:31:16"), std::string::npos) << message;
  EXPECT_NE(message.find("features[3].weights (distance)"), std::string::npos) << message;
}

TEST(Distance, CoincidentMarkersAreARuntimeFault) {
  auto f = makeDistance({}, 3, 2);
  Vector s(6);
  s << 0.01, 0.02, 0.03, 0.01, 0.02, 0.03;
  EXPECT_EQ(f.value(s)[0], 0.0);                                   // the value is defined...
  const std::string jac = runtimeFaultOf([&] { f.jacobian(s); });  // ...its derivative is not
  EXPECT_NE(jac.find("coincide"), std::string::npos) << jac;
  const std::string target = runtimeFaultOf([&] { targetAt(f, s); });
  EXPECT_NE(target.find("initial state"), std::string::npos) << target;
}

TEST(Distance, LineDeviationNeedsTargetFirst) {
  auto f = makeDistance({{"line_deviation", Value::boolean(true)}}, 2, 2);
  const std::string message = runtimeFaultOf([&] { f.value(Vector::Ones(4)); });
  EXPECT_NE(message.find("target(s0)"), std::string::npos) << message;
}

TEST(Distance, WrongMarkerCountNamesFeatureAndLine) {
  const std::string message = configErrorOf([] {
    makeDistance({{"markers", Value::integers({0, 1, 2}, at(23, 16))}}, 2, 4, 1);
  });
  EXPECT_NE(message.find("pipeline.yaml:23:16: error: features[1].markers (distance)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("expects 2 markers, got 3"), std::string::npos) << message;
}

TEST(Distance, OutOfRangeMarkerNamesFeatureAndLine) {
  const std::string message = configErrorOf([] {
    makeDistance({{"markers", Value::integers({0, 4}, at(12, 14))}}, 3, 4, 2);
  });
  EXPECT_NE(message.find("pipeline.yaml:12:14: error: features[2].markers (distance)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("marker index 4 is out of range: the pipeline has 4 markers"),
            std::string::npos)
      << message;
}

TEST(Distance, RepeatedMarkerIsAConfigError) {
  const std::string message = configErrorOf([] {
    makeDistance({{"markers", Value::integers({1, 1}, at(9, 14))}}, 2, 3);
  });
  EXPECT_NE(message.find("listed twice"), std::string::npos) << message;
}

TEST(Distance, TargetAndFactorTogetherIsAConfigError) {
  const std::string message = configErrorOf([] {
    makeDistance({{"target", Value::real(0.05)}, {"target_factor", Value::real(1.1, at(8, 20))}}, 2,
                 2);
  });
  EXPECT_NE(message.find("pipeline.yaml:8:20"), std::string::npos) << message;
}

TEST(Distance, WrongDimensionIsAConfigError) {
  const std::string message = configErrorOf([] { makeDistance({}, 4, 2); });
  EXPECT_NE(message.find("dimension 2 or 3"), std::string::npos) << message;
}

}  // namespace
}  // namespace softafford::test
