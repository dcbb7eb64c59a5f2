// Unit test of the example feature with the SDK's Jacobian checker.
#include <gtest/gtest.h>

#include <random>
#include <softafford/config_error.hpp>
#include <softafford/testing/jacobian_check.hpp>

#include "polygon_area_feature.hpp"

namespace {

using softafford::Value;
using softafford::Vector;

/// A validated parameter section, as the core would pass it (defaults filled in).
Value section(Value::MapEntries entries) {
  Value params = Value::map(std::move(entries), {"pipeline.yaml", 30, 5});
  params.assignPaths("features[0]");
  std::vector<softafford::Diagnostic> diagnostics;
  example::polygonAreaSchema()->validate(params, "polygon_area", diagnostics);
  for (const auto& d : diagnostics) ADD_FAILURE() << d.str();
  return params;
}

example::PolygonAreaFeature square(int dimension) {
  example::PolygonAreaFeature f(
      section({{"markers", Value::integers({0, 1, 2, 3})}, {"target_factor", Value::real(1.2)}}),
      softafford::PluginContext{});
  f.configure(dimension, 4);
  return f;
}

TEST(PolygonArea, UnitSquare) {
  Vector s(8);
  s << 0, 0, 1, 0, 1, 1, 0, 1;  // counter-clockwise
  auto f = square(2);
  EXPECT_NEAR(f.value(s)[0], 1.0, 1e-15);
  f.setReference(s);
  EXPECT_NEAR(f.target()[0], 1.2, 1e-15);
  Vector s3(12);
  s3 << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  EXPECT_NEAR(square(3).value(s3)[0], 1.0, 1e-15);
}

TEST(PolygonArea, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (int d : {2, 3}) {
    auto f = square(d);
    for (int trial = 0; trial < 20; ++trial) {
      Vector s(4 * d);
      for (int m = 0; m < 4; ++m) {  // a jittered 5 cm square
        for (int k = 0; k < d; ++k) s[d * m + k] = jitter(rng);
        s[d * m] += (m == 1 || m == 2) ? 0.05 : 0.0;
        s[d * m + 1] += (m >= 2) ? 0.05 : 0.0;
      }
      const auto check = softafford::testing::checkFeatureJacobian(f, s);
      EXPECT_LE(check.max_relative_error, 1e-7) << d << "D: " << check.describe();
    }
  }
}

TEST(PolygonArea, TwoMarkersIsAConfigError) {
  example::PolygonAreaFeature f(
      section({{"markers", Value::integers({0, 1}, {"pipeline.yaml", 31, 16})}}),
      softafford::PluginContext{});
  try {
    f.configure(2, 4);
    FAIL() << "expected ConfigError";
  } catch (const softafford::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("pipeline.yaml:31:16"), std::string::npos) << e.what();
  }
}

}  // namespace
