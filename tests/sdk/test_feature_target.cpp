// The `target` / `target_factor` pair of features (feature_support.hpp).
#include <gtest/gtest.h>

#include "softafford/feature_support.hpp"
#include "yaml_value.hpp"

namespace softafford {
namespace {

const FeatureTargetKeys kDistance{"distance", "m", /*positive=*/true, "1.05 stretch"};
const FeatureTargetKeys kArea{"area", "m^2", /*positive=*/false, ""};

struct Validated {
  Value section;
  std::vector<Diagnostic> out;
  std::string first() const { return out.empty() ? "(none)" : out[0].str(); }
};

Validated validate(const std::string& yaml, const FeatureTargetKeys& keys) {
  ParameterSchema schema;
  addFeatureTargetParameters(schema, keys);
  Validated v{core::parseYamlString(yaml, "cfg.yaml"), {}};
  schema.validate(v.section, "feature", v.out);
  return v;
}

TEST(FeatureTarget, SchemaNamesTheQuantity) {
  ParameterSchema schema;
  addFeatureTargetParameters(schema, kDistance);
  ASSERT_EQ(schema.specs().size(), 2u);
  EXPECT_EQ(schema.specs()[0].name(), "target");
  EXPECT_EQ(schema.specs()[0].summary(), "real, m, > 0, optional");
  EXPECT_EQ(schema.specs()[0].docText(),
            "absolute target distance; when absent, target_factor times the initial distance");
  EXPECT_EQ(schema.specs()[1].summary(), "real, > 0, default 1");
  EXPECT_EQ(schema.specs()[1].docText(),
            "target distance as a multiple of the initial distance (1.05 stretch)");
}

TEST(FeatureTarget, FactorOfTheInitialValueOrAbsolute) {
  EXPECT_EQ(featureTarget(validate("{}\n", kDistance).section, 0.1), 0.1);
  EXPECT_EQ(featureTarget(validate("target_factor: 1.15\n", kDistance).section, 0.1), 1.15 * 0.1);
  EXPECT_EQ(featureTarget(validate("target: 0.2\n", kDistance).section, 0.1), 0.2);
  // A signed quantity (a 2D area) may have a negative target.
  const Validated area = validate("target: -2.0e-3\n", kArea);
  ASSERT_TRUE(area.out.empty()) << area.first();
  EXPECT_EQ(featureTarget(area.section, 1e-3), -2e-3);
}

TEST(FeatureTarget, BadTargetsAreConfigErrors) {
  EXPECT_EQ(validate("target: 0\n", kDistance).first(),
            "cfg.yaml:1:9: error: target (feature): expected > 0, got 0");
  EXPECT_EQ(validate("target_factor: 0\n", kArea).first(),
            "cfg.yaml:1:16: error: target_factor (feature): expected > 0, got 0");
  const Validated both = validate("target: 0.2\ntarget_factor: 1.1\n", kDistance);
  ASSERT_TRUE(both.out.empty()) << both.first();
  try {
    checkFeatureTarget(both.section, kDistance, "distance");
    ADD_FAILURE() << "target and target_factor were both accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cfg.yaml:2:16: error: target_factor (distance): give either `target` (absolute "
              "distance) or `target_factor`, not both");
  }
  EXPECT_NO_THROW(
      checkFeatureTarget(validate("target: 0.2\n", kDistance).section, kDistance, "distance"));
}

}  // namespace
}  // namespace softafford
