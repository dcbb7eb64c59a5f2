// FeatureStack: stacking of real features, weights, loss (eq. 7), dL/ds and target markers.
#include "feature_stack.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "angle_feature.hpp"
#include "distance_feature.hpp"
#include "feature_test_util.hpp"
#include "multi_point_feature.hpp"
#include "softafford/controller.hpp"
#include "softafford/testing/jacobian_check.hpp"

namespace softafford::test {
namespace {

using core::FeatureStack;

constexpr int kDim = 3, kMarkers = 5;

template <class Feature>
std::shared_ptr<Feature> make(std::shared_ptr<const ParameterSchema> schema,
                              Value::MapEntries entries, const char* plugin, int index) {
  auto f = std::make_shared<Feature>(featureSection(*schema, std::move(entries), index),
                                     contextFor(plugin));
  f->configure(kDim, kMarkers);
  return f;
}

/// distance(0, 1) with line deviation, angle at 2 (cosine, lengths), multi_point {3, 4}.
FeatureStack threeFeatures() {
  FeatureStack stack;
  stack.add(make<distance::DistanceFeature>(distance::distanceSchema(),
                                            {{"markers", Value::integers({0, 1})},
                                             {"line_deviation", Value::boolean(true)},
                                             {"target_factor", Value::real(1.1)},
                                             {"line_weight", Value::real(7.0)}},
                                            "distance", 0),
            "distance");
  stack.add(make<angle::AngleFeature>(angle::angleSchema(),
                                      {{"markers", Value::integers({2, 0, 3})},
                                       {"form", Value::string("cosine")},
                                       {"target", Value::real(0.78)},
                                       {"keep_lengths", Value::boolean(true)},
                                       {"weights", Value::real(3.0)}},
                                      "angle", 1),
            "angle");
  stack.add(make<multi_point::MultiPointFeature>(multi_point::multiPointSchema(),
                                                 {{"markers", Value::integers({3, 4})},
                                                  {"offsets", Value::reals({0.01, 0.0, -0.02})},
                                                  {"weights", Value::real(2.0)}},
                                                 "multi_point", 2),
            "multi_point");
  return stack;
}

TEST(FeatureStack, SizesOffsetsAndNames) {
  const FeatureStack stack = threeFeatures();
  EXPECT_EQ(stack.featureCount(), 3);
  EXPECT_EQ(stack.size(), 5 + 3 + 6);
  EXPECT_EQ(stack.offset(0), 0);
  EXPECT_EQ(stack.offset(1), 5);
  EXPECT_EQ(stack.offset(2), 8);
  const auto names = stack.componentNames();
  ASSERT_EQ(names.size(), 14u);
  EXPECT_EQ(names[0], "f0_distance.distance");
  EXPECT_EQ(names[1], "f0_distance.dev0_u");
  EXPECT_EQ(names[5], "f1_angle.cosine");
  EXPECT_EQ(names[7], "f1_angle.leg3");
  EXPECT_EQ(names[13], "f2_multi_point.m4_z");
}

TEST(FeatureStack, ValueJacobianAndTargetsStackTheFeatures) {
  FeatureStack stack = threeFeatures();
  std::mt19937 rng(3);
  const Vector s0 = randomMarkers(rng, kDim, kMarkers);
  const Vector target = stack.target(s0);
  const Vector s = s0 + 0.2 * randomMarkers(rng, kDim, kMarkers);
  const Vector kappa = stack.value(s);
  const Matrix J = stack.jacobian(s);
  for (int i = 0; i < stack.featureCount(); ++i) {
    const auto& f = stack.feature(i);
    EXPECT_EQ(kappa.segment(stack.offset(i), f.size()), f.value(s));
    EXPECT_EQ(J.middleRows(stack.offset(i), f.size()), f.jacobian(s));
    EXPECT_EQ(target.segment(stack.offset(i), f.size()), f.target());
  }
  EXPECT_NEAR(target[0], 1.1 * (s0.segment<3>(3) - s0.segment<3>(0)).norm(), 1e-15);
  EXPECT_EQ(target.segment<4>(1), Eigen::Vector4d::Zero());
  EXPECT_EQ(target[5], 0.78);
  const auto check = testing::checkJacobian([&](const Vector& x) { return stack.value(x); }, s, J);
  EXPECT_LE(check.max_relative_error, 1e-7) << check.describe();
  std::printf("[ jacobian ] stack (distance+angle+multi_point, 3D): max rel err %.2e\n",
              check.max_relative_error);
}

TEST(FeatureStack, WeightsAreConcatenated) {
  const FeatureStack stack = threeFeatures();
  Vector expected(14);
  expected << 1, 7, 7, 7, 7, 3, 1e3, 1e3, 2, 2, 2, 2, 2, 2;
  EXPECT_EQ(stack.weights(), expected);
}

TEST(FeatureStack, LossAndGradient) {
  FeatureStack stack = threeFeatures();
  std::mt19937 rng(11);
  const Vector s0 = randomMarkers(rng, kDim, kMarkers);
  const Vector target = stack.target(s0);
  const Vector s = s0 + 0.1 * randomMarkers(rng, kDim, kMarkers);
  const Vector kappa = stack.value(s);
  double expected = 0.0;
  for (int k = 0; k < stack.size(); ++k)
    expected += 0.5 * stack.weights()[k] * std::pow(kappa[k] - target[k], 2);
  EXPECT_NEAR(stack.loss(kappa, target), expected, 1e-15 * expected);
  EXPECT_EQ(stack.loss(target, target), 0.0);

  // dL/ds against differences of L(s) = loss(value(s)).
  const Vector gradient = stack.lossGradient(s, target);
  const auto check = testing::checkJacobian(
      [&](const Vector& x) { return Vector::Constant(1, stack.loss(stack.value(x), target)); }, s,
      gradient.transpose());
  EXPECT_LE(check.max_relative_error, 1e-7) << check.describe();
  std::printf("[ jacobian ] stack loss gradient dL/ds: max rel err %.2e\n",
              check.max_relative_error);
  // The SDK's ControlInput computes the same gradient.
  ControlInput input;
  input.kappa = kappa;
  input.kappa_target = target;
  input.weights = stack.weights();
  input.dkappa_ds = stack.jacobian(s);
  EXPECT_TRUE(input.lossGradientMarkers().isApprox(gradient, 1e-14));
}

TEST(FeatureStack, TargetMarkerPositionsFromMultiPoint) {
  FeatureStack stack = threeFeatures();
  std::mt19937 rng(5);
  const Vector s0 = randomMarkers(rng, kDim, kMarkers);
  stack.target(s0);
  Vector positions = s0;
  std::vector<bool> used;
  ASSERT_TRUE(stack.targetMarkerPositions(s0, positions, used));
  EXPECT_EQ(used, (std::vector<bool>{false, false, false, true, true}));
  EXPECT_EQ(positions.head(9), s0.head(9));
  EXPECT_TRUE(positions.segment<3>(9).isApprox(s0.segment<3>(9) + Vector3(0.01, 0, -0.02)));
  EXPECT_TRUE(positions.segment<3>(12).isApprox(s0.segment<3>(12) + Vector3(0.01, 0, -0.02)));
}

TEST(FeatureStack, ANewReferenceReplacesTheOldOne) {
  // The reference is set only by setReference() (here through target(s0)); nothing is kept
  // from an earlier one: the distance target and the initial line follow s1.
  FeatureStack stack = threeFeatures();
  std::mt19937 rng(8);
  const Vector s0 = randomMarkers(rng, kDim, kMarkers);
  const Vector s1 = s0 + 0.5 * randomMarkers(rng, kDim, kMarkers);
  stack.target(s0);
  const Vector target = stack.target(s1);
  EXPECT_NEAR(target[0], 1.1 * (s1.segment<3>(3) - s1.segment<3>(0)).norm(), 1e-15);
  EXPECT_NEAR(stack.value(s1).segment<4>(1).norm(), 0.0, 1e-15);  // s1 is on its own line
  EXPECT_GT(stack.value(s0).segment<4>(1).norm(), 1e-3);          // s0 is not (measured 2e-2)
}

TEST(FeatureStack, NoTargetMarkersWithoutMultiPoint) {
  FeatureStack stack;
  stack.add(make<distance::DistanceFeature>(distance::distanceSchema(), {}, "distance", 0),
            "distance");
  Vector positions = Vector::Ones(15);
  std::vector<bool> used;
  EXPECT_FALSE(stack.targetMarkerPositions(Vector::Ones(15), positions, used));
}

TEST(FeatureStack, ConflictingTargetMarkersAreARuntimeFault) {
  FeatureStack stack;
  stack.add(make<multi_point::MultiPointFeature>(multi_point::multiPointSchema(),
                                                 {{"markers", Value::integers({1, 2})}},
                                                 "multi_point", 0),
            "multi_point");
  stack.add(make<multi_point::MultiPointFeature>(
                multi_point::multiPointSchema(),
                {{"markers", Value::integers({2})}, {"offsets", Value::reals({0, 0, 0.01})}},
                "multi_point", 1),
            "multi_point");
  Vector positions = Vector::Zero(15);
  std::vector<bool> used;
  const std::string message =
      runtimeFaultOf([&] { stack.targetMarkerPositions(Vector::Zero(15), positions, used); });
  EXPECT_NE(message.find("f1_multi_point and f0_multi_point"), std::string::npos) << message;
  EXPECT_NE(message.find("marker 2"), std::string::npos) << message;
}

/// A broken feature: NaN values, for the stack's guard.
class NanFeature : public FeatureDescriptor {
 public:
  void configure(int, int) override {}
  int size() const override { return 1; }
  std::vector<std::string> componentNames() const override { return {"nan"}; }
  Vector value(const Vector&) const override {
    return Vector::Constant(1, std::numeric_limits<double>::quiet_NaN());
  }
  Matrix jacobian(const Vector& s) const override { return Matrix::Zero(1, s.size()); }
  void setReference(const Vector&) override {}
  Vector target() const override { return Vector::Zero(1); }
  Vector weights() const override { return Vector::Ones(1); }
};

TEST(FeatureStack, NonFiniteFeatureValueIsARuntimeFault) {
  FeatureStack stack = threeFeatures();
  stack.add(std::make_shared<NanFeature>(), "broken");
  std::mt19937 rng(2);
  const Vector s = randomMarkers(rng, kDim, kMarkers);
  stack.target(s);
  const std::string message = runtimeFaultOf([&] { stack.value(s); });
  EXPECT_NE(message.find("f3_broken: value() is not finite"), std::string::npos) << message;
}

TEST(FeatureStack, WrongSizedMarkerVectorIsARuntimeFault) {
  const FeatureStack stack = threeFeatures();
  const std::string message = runtimeFaultOf([&] { stack.value(Vector::Ones(14)); });
  EXPECT_NE(message.find("expected d*e = 15"), std::string::npos) << message;
}

}  // namespace
}  // namespace softafford::test
