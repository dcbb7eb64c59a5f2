// softafford::testing::ControlInputBuilder: every field the run loop fills, consistent sizes,
// the loss as the core computes it, and a located complaint when sizes disagree.
#include <gtest/gtest.h>

#include <cmath>

#include <softafford/deformation_model.hpp>
#include <softafford/feature_descriptor.hpp>
#include <softafford/testing/control_input_builder.hpp>
#include <softafford/testing/plugin_loader.hpp>

namespace softafford::testing {
namespace {

std::string invalidArgumentOf(const ControlInputBuilder& builder) {
  try {
    builder.build();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected std::invalid_argument";
  return {};
}

// Given directly: L = 1/2 (2 * 0.5^2 + 3 * 1^2) = 1.75.
TEST(ControlInputBuilder, FeaturesGivenDirectly) {
  Vector s(4), kappa(2), target(2), weights(2);
  s << 0, 0, 1, 0;
  kappa << 1.5, 2.0;
  target << 1.0, 1.0;
  weights << 2.0, 3.0;
  const Matrix dkappa_ds = Matrix::Ones(2, 4);
  const ControlInput input = ControlInputBuilder(2, 1)
                                 .step(7, 0.02)
                                 .markers(s)
                                 .features(kappa, target, weights, dkappa_ds)
                                 .maxActionNorm(1e-3)
                                 .build();
  EXPECT_DOUBLE_EQ(input.loss, 1.75);
  EXPECT_EQ(input.step, 7);
  EXPECT_DOUBLE_EQ(input.time, 0.14);
  EXPECT_DOUBLE_EQ(input.dt, 0.02);
  EXPECT_EQ(input.marker_valid, std::vector<bool>(2, true));
  EXPECT_EQ(input.contact_positions, Vector::Zero(2));
  EXPECT_EQ(input.previous_action, Vector::Zero(2));
  EXPECT_DOUBLE_EQ(input.limits.max_action_norm, 1e-3);
  EXPECT_EQ(input.model, nullptr);
  // dL/ds = dkappa_ds^T Q (kappa - kappa*) = (2 * 0.5 + 3 * 1) per column.
  EXPECT_EQ(input.lossGradientMarkers(), Vector::Constant(4, 4.0));
  // ControlInput::features: the given features' first-order expansion about the markers.
  ASSERT_NE(input.features, nullptr);
  EXPECT_EQ(input.features->size(), 2);
  EXPECT_EQ(input.features->value(s), kappa);
  EXPECT_EQ(input.features->jacobian(s), dkappa_ds);
  Vector moved = s;
  moved[1] += 0.25;  // every component has slope 1 in every coordinate
  EXPECT_EQ(input.features->value(moved), kappa + Vector::Constant(2, 0.25));
  EXPECT_THROW(input.features->value(Vector::Zero(3)), RuntimeFault);
}

// From a feature and a model: markers Phi q, the contacts' positions, kappa* from s0.
TEST(ControlInputBuilder, FeaturesFromAFeatureAndAModel) {
  PluginLoader plugins;
  auto model = plugins.create<DeformationModel>(
      "plugin: pd\nmesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}\n"
      "fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n");
  model->setContacts({55, 98});
  model->setMarkers({{{93}, {1.0}}, {{105}, {1.0}}});
  auto distance = plugins.create<FeatureDescriptor>(
      "plugin: distance\nmarkers: [0, 1]\ntarget_factor: 1.1\nweights: [10.0]\n");
  distance->configure(2, 2);
  const ControlInput input = ControlInputBuilder(2, 2).model(*model).feature(*distance).build();
  // Node 93 is (0.05, 0.08), node 105 (0.06, 0.09): distance sqrt(2) cm, target 1.1 times it.
  Vector s(4);
  s << 0.05, 0.08, 0.06, 0.09;
  EXPECT_TRUE(input.markers.isApprox(s, 1e-14));
  const double r = std::sqrt(2e-4);
  EXPECT_NEAR(input.kappa[0], r, 1e-15);
  EXPECT_NEAR(input.kappa_target[0], 1.1 * r, 1e-15);
  EXPECT_NEAR(input.loss, 0.5 * 10.0 * std::pow(0.1 * r, 2), 1e-18);
  EXPECT_EQ(input.dkappa_ds.rows(), 1);
  EXPECT_EQ(input.dkappa_ds.cols(), 4);
  Vector contacts(4);  // node 55 (0.0, 0.05), node 98 (0.1, 0.08)
  contacts << 0.0, 0.05, 0.1, 0.08;
  EXPECT_TRUE(input.contact_positions.isApprox(contacts, 1e-14));
  EXPECT_EQ(input.model, model.get());
  // The targets come from the reference markers when given.
  Vector s0 = s;
  s0[2] = 0.07;  // marker 1 at (0.07, 0.09): initial distance sqrt(5) cm
  auto other = plugins.create<FeatureDescriptor>("plugin: distance\nmarkers: [0, 1]\n");
  other->configure(2, 2);
  EXPECT_NEAR(
      ControlInputBuilder(2, 2).model(*model).reference(s0).feature(*other).build().kappa_target[0],
      std::sqrt(5e-4), 1e-15);
}

// ControlInput::features with configured features: the stacked features at any markers,
// valid after the builder is gone; its Jacobian against central differences of its values.
TEST(ControlInputBuilder, FeaturesAtOtherMarkersFromTheConfiguredFeatures) {
  PluginLoader plugins;
  auto distance = plugins.create<FeatureDescriptor>("plugin: distance\nmarkers: [0, 1]\n");
  auto line = plugins.create<FeatureDescriptor>(
      "plugin: distance\nmarkers: [0, 1]\nline_deviation: true\n");
  distance->configure(2, 2);
  line->configure(2, 2);
  Vector s(4);
  s << 0.05, 0.08, 0.06, 0.09;
  const ControlInput input =
      ControlInputBuilder(2, 1).markers(s).feature(*distance).feature(*line).build();
  ASSERT_NE(input.features, nullptr);
  const int o = distance->size() + line->size();
  ASSERT_EQ(input.features->size(), o);
  ASSERT_EQ(o, 4);  // distance; distance and the two markers' deviations from their line
  // At the measured markers it is what the input holds.
  EXPECT_TRUE(input.features->value(s).isApprox(input.kappa, 1e-15));
  EXPECT_TRUE(input.features->jacobian(s).isApprox(input.dkappa_ds, 1e-15));
  // At other markers: the distance is |s_1 - s_0| there (3 cm and 4 cm apart: 5 cm).
  Vector p(4);
  p << 0.0, 0.0, 0.03, 0.04;
  const Vector kappa = input.features->value(p);
  EXPECT_NEAR(kappa[0], 0.05, 1e-15);
  EXPECT_NEAR(kappa[1], 0.05, 1e-15);
  EXPECT_EQ(kappa.segment(1, 3), line->value(p));
  const Matrix J = input.features->jacobian(p);
  const double h = 1e-7;
  for (int k = 0; k < 4; ++k) {
    Vector plus = p, minus = p;
    plus[k] += h;
    minus[k] -= h;
    const Vector column = (input.features->value(plus) - input.features->value(minus)) / (2 * h);
    EXPECT_LT((J.col(k) - column).norm(), 1e-7) << k;  // central differences: O(h^2) + round-off
  }
}

TEST(ControlInputBuilder, SizesThatDisagreeAreNamed) {
  Vector s(4), two(2), three(3);
  s.setZero();
  two.setZero();
  three.setZero();
  const Matrix j = Matrix::Zero(2, 4);
  EXPECT_NE(invalidArgumentOf(ControlInputBuilder(2, 1).markers(s).features(two, three, two, j))
                .find("kappa_target has 3 entries, expected 2"),
            std::string::npos);
  EXPECT_NE(invalidArgumentOf(
                ControlInputBuilder(2, 1).markers(s).features(two, two, two, Matrix::Zero(2, 6)))
                .find("dkappa_ds columns has 6 entries, expected 4"),
            std::string::npos);
  EXPECT_NE(invalidArgumentOf(ControlInputBuilder(2, 1).markers(s).previousAction(three))
                .find("previousAction has 3 entries, expected 2"),
            std::string::npos);
  EXPECT_NE(invalidArgumentOf(ControlInputBuilder(2, 1).markers(three)).find("not a multiple"),
            std::string::npos);
  EXPECT_NE(invalidArgumentOf(ControlInputBuilder(2, 1).markers(s).markerValid({true}))
                .find("markerValid has 1 entries, expected 2"),
            std::string::npos);
  EXPECT_NE(invalidArgumentOf(ControlInputBuilder(2, 1)).find("no markers() and no model()"),
            std::string::npos);
}

}  // namespace
}  // namespace softafford::testing
