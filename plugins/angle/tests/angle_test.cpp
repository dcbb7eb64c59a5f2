// The `angle` feature in its three forms: values, Jacobians vs finite differences, targets,
// leg lengths, degenerate input and configuration errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "angle_feature.hpp"
#include "feature_test_util.hpp"
#include "softafford/testing/jacobian_check.hpp"

namespace softafford::test {
namespace {

using angle::AngleFeature;
using angle::angleSchema;

AngleFeature makeAngle(Value::MapEntries entries, int d, int e, int index = 0) {
  AngleFeature f(featureSection(*angleSchema(), std::move(entries), index), contextFor("angle"));
  f.configure(d, e);
  return f;
}

TEST(Angle, ValuesOfA60DegreeCorner) {
  // Vertex marker 1 at the origin, legs of lengths 2 and 3 at 0 and 60 degrees.
  Vector s(6);
  s << 2.0, 0.0, 0.0, 0.0, 1.5, 1.5 * std::sqrt(3.0);
  const Value::MapEntries vertex_first = {{"markers", Value::integers({1, 0, 2})},
                                          {"keep_lengths", Value::boolean(true)}};
  auto entries = [&](const char* form) {
    auto e = vertex_first;
    e.emplace_back("form", Value::string(form));
    return e;
  };
  const Vector dot = makeAngle(entries("dot"), 2, 3).value(s);
  EXPECT_NEAR(dot[0], 3.0, 1e-14);  // 2 * 3 * cos 60
  EXPECT_NEAR(dot[1], 2.0, 1e-15);
  EXPECT_NEAR(dot[2], 3.0, 1e-15);
  EXPECT_NEAR(makeAngle(entries("cosine"), 2, 3).value(s)[0], 0.5, 1e-15);
  EXPECT_NEAR(makeAngle(entries("radians"), 2, 3).value(s)[0], std::numbers::pi / 3, 1e-15);
  EXPECT_EQ(makeAngle(entries("cosine"), 2, 3).componentNames(),
            (std::vector<std::string>{"cosine", "leg0", "leg2"}));
}

/// Random markers whose corner (vertex, end_a, end_b) has legs >= 5 mm and sin(angle) >= 0.05,
/// so that central differences with the default step (~5e-6 m) resolve the derivative; the
/// near-degenerate cases are tested separately with a matching step.
Vector wellShapedCorner(std::mt19937& rng, int d, int e, int vertex, int end_a, int end_b) {
  while (true) {
    const Vector s = randomMarkers(rng, d, e);
    const Vector a = s.segment(d * end_a, d) - s.segment(d * vertex, d);
    const Vector b = s.segment(d * end_b, d) - s.segment(d * vertex, d);
    const double cosine = a.dot(b) / (a.norm() * b.norm());
    if (a.norm() >= 5e-3 && b.norm() >= 5e-3 && 1.0 - cosine * cosine >= 0.05 * 0.05) return s;
  }
}

TEST(Angle, JacobianMatchesFiniteDifferences) {
  for (const char* form : {"dot", "cosine", "radians"}) {
    for (int d : {2, 3}) {
      for (bool lengths : {false, true}) {
        std::mt19937 rng(1000 + d * 10 + (lengths ? 1 : 0) + form[0]);
        double worst = 0.0;
        for (int trial = 0; trial < 50; ++trial) {
          auto f = makeAngle({{"form", Value::string(form)},
                              {"markers", Value::integers({2, 4, 0})},
                              {"keep_lengths", Value::boolean(lengths)}},
                             d, 5);
          const Vector s = wellShapedCorner(rng, d, 5, 2, 4, 0);
          const auto check = testing::checkFeatureJacobian(f, s);
          EXPECT_LE(check.max_relative_error, 1e-7) << form << " " << d << "D " << check.describe();
          worst = std::max(worst, check.max_relative_error);
        }
        std::printf("[ jacobian ] angle %-7s %dD keep_lengths=%d: max rel err %.2e (50 configs)\n",
                    form, d, lengths, worst);
      }
    }
  }
}

TEST(Angle, RadiansJacobianNearStraightAngleStaysAccurate) {
  // 179 degrees: 0.5 mm from the kink at pi (leg 0.03 m) but still differentiable. The
  // difference step must stay well inside that distance.
  auto f = makeAngle({{"form", Value::string("radians")}}, 2, 3);
  const double theta = std::numbers::pi * 179.0 / 180.0;
  Vector s(6);
  s << 0.0, 0.0, 0.04, 0.0, 0.03 * std::cos(theta), 0.03 * std::sin(theta);
  EXPECT_NEAR(f.value(s)[0], theta, 1e-12);
  testing::JacobianCheckOptions options;
  options.absolute_step = 1e-7;  // m
  const auto check = testing::checkFeatureJacobian(f, s, options);
  EXPECT_LE(check.max_relative_error, 1e-7) << check.describe();
}

TEST(Angle, TargetsCosineAbsoluteOffsetAndLengths) {
  Vector s0(6);
  s0 << 0.0, 0.0, 0.02, 0.0, 0.0, 0.03;  // right angle at marker 0, legs 0.02 and 0.03 m
  auto cosine = makeAngle({{"form", Value::string("cosine")},
                           {"target", Value::real(0.78)},
                           {"keep_lengths", Value::boolean(true)}},
                          2, 3);
  const Vector t = targetAt(cosine, s0);
  EXPECT_EQ(t[0], 0.78);
  EXPECT_NEAR(t[1], 0.02, 1e-16);
  EXPECT_NEAR(t[2], 0.03, 1e-16);
  EXPECT_EQ(cosine.weights(), Vector3(1.0, 1e3, 1e3));  // setup.md: leg weight 1e3
  auto radians =
      makeAngle({{"form", Value::string("radians")}, {"target_offset", Value::real(-0.25)}}, 2, 3);
  EXPECT_NEAR(targetAt(radians, s0)[0], std::numbers::pi / 2 - 0.25, 1e-15);
  auto dot = makeAngle({}, 2, 3);
  EXPECT_NEAR(targetAt(dot, s0)[0], 0.0, 1e-18);
  EXPECT_EQ(dot.size(), 1);
}

TEST(Angle, OffsetLeavingTheCosineRangeIsAConfigError) {
  Vector s0(6);
  s0 << 0.0, 0.0, 0.02, 0.0, 0.02, 0.0001;  // nearly straight: cos ~ 1
  auto f = makeAngle(
      {{"form", Value::string("cosine")}, {"target_offset", Value::real(0.5, at(27, 22))}}, 2, 3);
  const std::string message = configErrorOf([&] { targetAt(f, s0); });
  EXPECT_NE(message.find("pipeline.yaml:27:22"), std::string::npos) << message;
}

TEST(Angle, ZeroLengthLegIsARuntimeFault) {
  Vector s(9);
  s << 0.01, 0.01, 0.0, 0.01, 0.01, 0.0, 0.03, 0.0, 0.0;  // marker 1 on the vertex
  auto cosine = makeAngle({{"form", Value::string("cosine")}}, 3, 3);
  const std::string message = runtimeFaultOf([&] { cosine.value(s); });
  EXPECT_NE(message.find("marker 1 coincides with the vertex marker 0"), std::string::npos)
      << message;
  auto dot = makeAngle({{"keep_lengths", Value::boolean(true)}}, 3, 3);
  EXPECT_EQ(dot.value(s)[0], 0.0);           // a . b with a = 0: defined
  runtimeFaultOf([&] { dot.jacobian(s); });  // |a| is not differentiable at 0
  auto radians = makeAngle({{"form", Value::string("radians")}}, 3, 3);
  runtimeFaultOf([&] { radians.jacobian(s); });
}

TEST(Angle, CollinearLegsMakeTheRadiansJacobianARuntimeFault) {
  Vector s(6);
  s << 0.0, 0.0, 0.02, 0.0, -0.03, 0.0;  // straight angle
  auto radians = makeAngle({{"form", Value::string("radians")}}, 2, 3);
  EXPECT_NEAR(radians.value(s)[0], std::numbers::pi, 1e-15);
  const std::string message = runtimeFaultOf([&] { radians.jacobian(s); });
  EXPECT_NE(message.find("collinear"), std::string::npos) << message;
  // The cosine form is smooth there.
  auto cosine = makeAngle({{"form", Value::string("cosine")}}, 2, 3);
  const auto check = testing::checkFeatureJacobian(cosine, s);
  EXPECT_LE(check.max_relative_error, 1e-7) << check.describe();
}

TEST(Angle, WrongMarkerCountNamesFeatureAndLine) {
  const std::string message = configErrorOf([] {
    makeAngle({{"markers", Value::integers({0, 1}, at(41, 16))}}, 2, 3, 2);
  });
  EXPECT_NE(message.find("pipeline.yaml:41:16: error: features[2].markers (angle)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("expects 3 markers, got 2"), std::string::npos) << message;
}

TEST(Angle, OutOfRangeMarkerNamesFeatureAndLine) {
  const std::string message = configErrorOf([] {
    makeAngle({{"markers", Value::integers({0, 1, -1}, at(15, 16))}}, 2, 3);
  });
  EXPECT_NE(message.find("pipeline.yaml:15:16: error: features[0].markers (angle)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("marker index -1 is out of range"), std::string::npos) << message;
}

TEST(Angle, TargetOutsideFormRangeIsAConfigError) {
  const std::string cosine = configErrorOf([] {
    makeAngle({{"form", Value::string("cosine")}, {"target", Value::real(1.5, at(30, 15))}}, 2, 3);
  });
  EXPECT_NE(cosine.find("pipeline.yaml:30:15"), std::string::npos) << cosine;
  EXPECT_NE(cosine.find("[-1, 1]"), std::string::npos) << cosine;
  const std::string radians = configErrorOf([] {
    makeAngle({{"form", Value::string("radians")}, {"target", Value::real(4.0)}}, 2, 3);
  });
  EXPECT_NE(radians.find("[0, pi]"), std::string::npos) << radians;
}

}  // namespace
}  // namespace softafford::test
