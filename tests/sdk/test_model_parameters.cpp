// The material, time step and gravity every model plugin declares through the SDK: one set
// of bounds and defaults, Lame parameters against values written from E and nu.
#include <gtest/gtest.h>

#include "softafford/material_parameters.hpp"
#include "softafford/model_step_parameters.hpp"
#include "yaml_value.hpp"

namespace softafford {
namespace {

ParameterSchema modelSchema() {
  ParameterSchema s;
  addMaterialParameters(s);
  addTimeStepParameter(s);
  addGravityParameter(s);
  return s;
}

struct Validated {
  Value section;
  std::vector<Diagnostic> out;
  std::string first() const { return out.empty() ? "(none)" : out[0].str(); }
};

Validated validate(const std::string& yaml) {
  Validated v{core::parseYamlString(yaml, "cfg.yaml"), {}};
  modelSchema().validate(v.section, "model", v.out);
  return v;
}

TEST(MaterialParameters, DefaultsAreIsotropicMaterials) {
  const Validated v = validate("{}\n");
  ASSERT_TRUE(v.out.empty()) << v.first();
  const IsotropicMaterial m = readMaterialParameters(v.section);
  const IsotropicMaterial defaults;
  EXPECT_EQ(m.youngs_modulus, defaults.youngs_modulus);
  EXPECT_EQ(m.poisson_ratio, defaults.poisson_ratio);
  EXPECT_EQ(m.density, defaults.density);
  EXPECT_EQ(m.thickness, defaults.thickness);
  EXPECT_EQ(m.youngs_modulus, 1e4);  // the values the pd and fem plugins always had
  EXPECT_EQ(m.poisson_ratio, 0.4);
  EXPECT_EQ(m.density, 1000.0);
  EXPECT_EQ(m.thickness, 1.0);
  EXPECT_FALSE(v.section.has("dt"));
  EXPECT_FALSE(v.section.has("gravity"));
}

TEST(MaterialParameters, BoundsAreThoseOfAStableIsotropicLaw) {
  // -1 < nu < 0.5 (shear and bulk modulus positive), E > 0, density > 0, thickness > 0.
  for (const char* ok : {"poisson_ratio: -0.99", "poisson_ratio: 0.0", "poisson_ratio: 0.499",
                         "density: 1.0e-3", "youngs_modulus: 1.0e-3"}) {
    const Validated v = validate(std::string(ok) + "\n");
    EXPECT_TRUE(v.out.empty()) << ok << ": " << v.first();
  }
  const std::pair<const char*, const char*> bad[] = {
      {"poisson_ratio: -1",
       "cfg.yaml:1:16: error: poisson_ratio (model): expected > -1 and < "
       "0.5, got -1"},
      {"poisson_ratio: 0.5",
       "cfg.yaml:1:16: error: poisson_ratio (model): expected > -1 and < "
       "0.5, got 0.5"},
      {"density: 0", "cfg.yaml:1:10: error: density (model): expected > 0, got 0"},
      {"youngs_modulus: 0", "cfg.yaml:1:17: error: youngs_modulus (model): expected > 0, got 0"},
      {"thickness: -1", "cfg.yaml:1:12: error: thickness (model): expected > 0, got -1"},
  };
  for (const auto& [yaml, message] : bad) {
    const Validated v = validate(std::string(yaml) + "\n");
    ASSERT_EQ(v.out.size(), 1u) << yaml;
    EXPECT_EQ(v.out[0].str(), message);
  }
}

TEST(MaterialParameters, LameParametersFromYoungAndPoisson) {
  // nu = 1/4 gives lambda = mu = E / 2.5; nu = 0 gives lambda = 0, mu = E / 2.
  IsotropicMaterial m;
  m.youngs_modulus = 1e4;
  m.poisson_ratio = 0.25;
  EXPECT_NEAR(m.mu(), 4000.0, 1e-9);
  EXPECT_NEAR(m.lambda(), 4000.0, 1e-9);
  m.poisson_ratio = 0.0;
  EXPECT_NEAR(m.mu(), 5000.0, 1e-9);
  EXPECT_EQ(m.lambda(), 0.0);
  // An auxetic material: lambda < 0 but the bulk modulus lambda + 2 mu / 3 > 0.
  m.poisson_ratio = -0.5;
  EXPECT_NEAR(m.mu(), 1e4, 1e-9);
  EXPECT_LT(m.lambda(), 0.0);
  EXPECT_NEAR(m.lambda() + 2.0 * m.mu() / 3.0, 1e4 / (3.0 * (1.0 - 2.0 * -0.5)), 1e-9);
  EXPECT_TRUE(m.withinBounds());
  // Negative controls: each bound violated on its own.
  for (auto broken : {+[](IsotropicMaterial& x) { x.poisson_ratio = 0.5; },
                      +[](IsotropicMaterial& x) { x.poisson_ratio = -1.0; },
                      +[](IsotropicMaterial& x) { x.density = 0.0; },
                      +[](IsotropicMaterial& x) { x.youngs_modulus = 0.0; },
                      +[](IsotropicMaterial& x) { x.thickness = 0.0; }}) {
    IsotropicMaterial x;
    broken(x);
    EXPECT_FALSE(x.withinBounds());
  }
}

TEST(ModelStepParameters, TimeStepDefaultsToThePipelines) {
  PluginContext context;
  context.dt = 0.02;
  EXPECT_EQ(readTimeStep(validate("{}\n").section, context, "model"), 0.02);
  EXPECT_EQ(readTimeStep(validate("dt: 0.002\n").section, context, "model"), 0.002);
  const Validated zero = validate("dt: 0\n");
  EXPECT_EQ(zero.first(), "cfg.yaml:1:5: error: dt (model): expected > 0, got 0");
  context.dt = 0.0;  // a bare unit test's context
  try {
    readTimeStep(validate("{}\n").section, context, "model");
    ADD_FAILURE() << "a zero time step was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the time step must be > 0, got 0.0 s (the pipeline's dt"),
              std::string::npos)
        << e.what();
  }
}

TEST(ModelStepParameters, GravityHasTheMeshsDimension) {
  EXPECT_EQ(readGravity(validate("{}\n").section, 3, "model"), Vector::Zero(3));
  const Vector g = readGravity(validate("gravity: [0, -9.81]\n").section, 2, "model");
  ASSERT_EQ(g.size(), 2);
  EXPECT_EQ(g[1], -9.81);
  try {
    readGravity(validate("gravity: [0, -9.81]\n").section, 3, "model");
    ADD_FAILURE() << "2 components were accepted for a 3D mesh";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cfg.yaml:1:10: error: gravity (model): expected 3 components (the mesh's "
              "dimension), got 2");
  }
}

}  // namespace
}  // namespace softafford
