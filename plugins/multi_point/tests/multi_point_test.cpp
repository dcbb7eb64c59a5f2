// The `multi_point` feature: stacked positions, target sources (absolute, offsets, CSV),
// target marker positions, CSV errors and configuration errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "feature_test_util.hpp"
#include "multi_point_feature.hpp"
#include "softafford/testing/jacobian_check.hpp"

namespace softafford::test {
namespace {

using multi_point::MultiPointFeature;
using multi_point::multiPointSchema;

MultiPointFeature makeMultiPoint(Value::MapEntries entries, int d, int e, int index = 0,
                                 const std::string& base_dir = {}) {
  MultiPointFeature f(featureSection(*multiPointSchema(), std::move(entries), index, base_dir),
                      contextFor("multi_point"));
  f.configure(d, e);
  return f;
}

/// Writes `text` to a fresh file in the test temp dir and returns its path.
std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/softafford_features_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(MultiPoint, StacksChosenMarkersInOrder) {
  auto f = makeMultiPoint({{"markers", Value::integers({2, 0})}}, 3, 3);
  Vector s(9);
  s << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  EXPECT_EQ(f.value(s), (Vector(6) << 7, 8, 9, 1, 2, 3).finished());
  EXPECT_EQ(f.componentNames(),
            (std::vector<std::string>{"m2_x", "m2_y", "m2_z", "m0_x", "m0_y", "m0_z"}));
  const Matrix J = f.jacobian(s);
  EXPECT_EQ(J.rows(), 6);
  EXPECT_EQ(J.cols(), 9);
  EXPECT_EQ(J.sum(), 6.0);
  EXPECT_EQ(J(0, 6), 1.0);
  EXPECT_EQ(J(5, 2), 1.0);
}

TEST(MultiPoint, DefaultsToAllMarkersAndBenchSize) {
  auto f = makeMultiPoint({}, 3, 4);  // the bench: four markers, kappa in R^12
  EXPECT_EQ(f.size(), 12);
  EXPECT_EQ(f.weights(), Vector::Ones(12));
}

TEST(MultiPoint, JacobianMatchesFiniteDifferences) {
  for (int d : {2, 3}) {
    std::mt19937 rng(50 + d);
    double worst = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      auto f = makeMultiPoint({{"markers", Value::integers({3, 1, 4})}}, d, 5);
      const auto check = testing::checkFeatureJacobian(f, randomMarkers(rng, d, 5));
      EXPECT_LE(check.max_relative_error, 1e-7) << check.describe();
      worst = std::max(worst, check.max_relative_error);
    }
    std::printf("[ jacobian ] multi_point %dD: max rel err %.2e (20 configs)\n", d, worst);
  }
}

TEST(MultiPoint, OffsetTargetOfTheLiverControlPoint) {
  // One control point, target displacement [-0.04, 0.06, 0.01] m (paper Fig. 9).
  auto f = makeMultiPoint(
      {{"markers", Value::integers({1})}, {"offsets", Value::reals({-0.04, 0.06, 0.01})}}, 3, 2);
  Vector s0(6);
  s0 << 0.0, 0.0, 0.0, 0.1, 0.2, 0.05;
  EXPECT_TRUE(targetAt(f, s0).isApprox(Vector3(0.06, 0.26, 0.06), 1e-15));
  Vector positions = s0;
  std::vector<bool> used;
  ASSERT_TRUE(f.targetMarkerPositions(positions, used));
  EXPECT_EQ(used, (std::vector<bool>{false, true}));
  EXPECT_EQ(positions.head<3>(), s0.head<3>());  // untouched
  EXPECT_TRUE(positions.tail<3>().isApprox(Vector3(0.06, 0.26, 0.06), 1e-15));
}

TEST(MultiPoint, AbsoluteAndPerMarkerOffsetTargets) {
  Vector s0(4);
  s0 << 0.01, 0.02, 0.03, 0.04;
  auto absolute = makeMultiPoint({{"targets", Value::reals({1, 2, 3, 4})}}, 2, 2);
  EXPECT_EQ(targetAt(absolute, s0), Eigen::Vector4d(1, 2, 3, 4));
  auto per_marker = makeMultiPoint({{"offsets", Value::reals({1, 2, 3, 4})}}, 2, 2);
  EXPECT_TRUE(targetAt(per_marker, s0).isApprox(Eigen::Vector4d(1.01, 2.02, 3.03, 4.04), 1e-15));
  auto hold = makeMultiPoint({}, 2, 2);
  EXPECT_EQ(targetAt(hold, s0), s0);
}

TEST(MultiPoint, TargetsFromCsvFile) {
  const std::string path = writeFile("targets_ok.csv",
                                     "# bench targets\n"
                                     "marker, x, y, z\r\n"
                                     "\n"
                                     "3, 0.1, 0.2, 0.3\n"
                                     "0,-1e-2,2.5e-2,0\n");
  auto f = makeMultiPoint(
      {{"markers", Value::integers({0, 3})}, {"target_file", Value::string(path)}}, 3, 4);
  const Vector t = targetAt(f, Vector::Zero(12));
  EXPECT_EQ(t, (Vector(6) << -0.01, 0.025, 0.0, 0.1, 0.2, 0.3).finished());
}

TEST(MultiPoint, RelativeCsvPathIsResolvedAgainstTheConfigFolder) {
  const std::string path = writeFile("targets_rel.csv", "0,1,2\n");
  auto f = makeMultiPoint({{"markers", Value::integers({0})},
                           {"target_file", Value::string("softafford_features_targets_rel.csv")}},
                          2, 1, 0, ::testing::TempDir());
  EXPECT_EQ(targetAt(f, Vector::Zero(2)), Vector2(1, 2));
}

struct CsvCase {
  const char* name;
  const char* text;
  const char* location;  // expected "FILE:LINE:COL" suffix after the path
  const char* message;
};

TEST(MultiPoint, BadCsvIsAConfigErrorAtFileAndLine) {
  const CsvCase cases[] = {
      {"not_a_number", "marker,x,y,z\n0,0.1,abc,0.3\n", ":2:7: error:", "finite number"},
      {"nan", "0,0.1,nan,0.3\n", ":1:7: error:", "finite number"},
      {"field_count", "0,0.1,0.2,0.3\n1,0.1,0.2\n", ":2:1: error:", "line 1 has 4"},
      {"bad_marker", "# c\nx1,0.1,0.2,0.3\n", ":2:1: error:", "non-negative integer"},
      {"two_fields", "0,0.1\n", ":1:1: error:", "expected marker,x,y"},
      {"wrong_dimension", "0,0.1,0.2\n1,0.1,0.2\n", ":1:1: error:", "pipeline is 3D"},
      {"unknown_marker", "0,0,0,0\n2,0,0,0\n", ":2:1: error:", "not one of the feature's"},
      {"duplicate", "0,0,0,0\n1,0,0,0\n0,1,1,1\n", ":3:1: error:", "already has a row (line 1)"},
      {"missing", "0,0,0,0\n", ": error:", "marker 1 has no row"},
      {"empty", "# nothing\n", ": error:", "no target rows"},
  };
  for (const CsvCase& c : cases) {
    const std::string path = writeFile(std::string("bad_") + c.name + ".csv", c.text);
    const std::string message = configErrorOf([&] {
      makeMultiPoint(
          {{"markers", Value::integers({0, 1})}, {"target_file", Value::string(path, at(33, 18))}},
          3, 2, 1);
    });
    EXPECT_NE(message.find(path + c.location), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find("features[1].target_file (multi_point)"), std::string::npos)
        << c.name << ": " << message;
    EXPECT_NE(message.find(c.message), std::string::npos) << c.name << ": " << message;
  }
}

TEST(MultiPoint, MissingCsvFileIsAConfigErrorAtTheKey) {
  const std::string message = configErrorOf([] {
    makeMultiPoint({{"target_file", Value::string("/nonexistent/t.csv", at(33, 18))}}, 3, 2);
  });
  EXPECT_NE(message.find("pipeline.yaml:33:18"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot read"), std::string::npos) << message;
}

TEST(MultiPoint, TwoTargetSourcesIsAConfigError) {
  const std::string message = configErrorOf([] {
    makeMultiPoint(
        {{"targets", Value::reals({0, 0})}, {"offsets", Value::reals({0, 0}, at(5, 14))}}, 2, 1);
  });
  EXPECT_NE(message.find("pipeline.yaml:5:14"), std::string::npos) << message;
  EXPECT_NE(message.find("give one of"), std::string::npos) << message;
}

TEST(MultiPoint, TargetAndOffsetLengthsAreDeclaredInTheSchema) {
  // The core checks them (checkDimensionLengths) before configure(): d*k targets, d or d*k
  // offsets, with k the markers the feature uses.
  auto problems = [](Value::MapEntries entries, int d, int e) {
    const Value section = featureSection(*multiPointSchema(), std::move(entries));
    std::vector<Diagnostic> out;
    checkDimensionLengths(*multiPointSchema(), section, d, e, "multi_point", out);
    return out;
  };
  const auto wrong = problems({{"targets", Value::reals({0, 0, 0}, at(6, 14))}}, 2, 2);
  ASSERT_EQ(wrong.size(), 1u);
  EXPECT_EQ(wrong[0].str(),
            "pipeline.yaml:6:14: error: features[0].targets (multi_point): expected d*markers = "
            "2*2 = 4 numbers (the pipeline is 2D), got 3");
  EXPECT_TRUE(problems({{"targets", Value::reals({0, 0, 0, 0})}}, 2, 2).empty());
  EXPECT_TRUE(problems({{"offsets", Value::reals({0, 0, 0})}}, 3, 4).empty());
  EXPECT_TRUE(problems({{"offsets", Value::reals({0, 0, 0, 0, 0, 0})},
                        {"markers", Value::integers({1, 3})}},
                       3, 4)
                  .empty());
  const auto offsets = problems({{"offsets", Value::reals({0, 0, 0, 0}, at(7, 14))}}, 3, 4);
  ASSERT_EQ(offsets.size(), 1u);
  EXPECT_NE(offsets[0].message.find("expected d = 3 or d*markers = 3*4 = 12 numbers"),
            std::string::npos)
      << offsets[0].message;
  EXPECT_EQ(multiPointSchema()->find("offsets")->summary(),
            "real vector of d or d*markers, m, optional");
}

TEST(MultiPoint, OutOfRangeMarkerNamesFeatureAndLine) {
  const std::string message = configErrorOf([] {
    makeMultiPoint({{"markers", Value::integers({0, 1, 2, 7}, at(18, 16))}}, 3, 4, 0);
  });
  EXPECT_NE(message.find("pipeline.yaml:18:16: error: features[0].markers (multi_point)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("marker index 7 is out of range"), std::string::npos) << message;
}

TEST(MultiPoint, EmptyMarkerListIsAConfigError) {
  const std::string message = configErrorOf([] {
    makeMultiPoint({{"markers", Value::list({}, at(18, 16))}}, 3, 4, 0);
  });
  EXPECT_NE(message.find("expects at least 1 marker"), std::string::npos) << message;
}

}  // namespace
}  // namespace softafford::test
