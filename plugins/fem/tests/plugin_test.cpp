// The `fem` plugin through the core's loader: YAML -> schema validation -> factory, the
// parameters' effect, and located errors for bad configurations.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "plugin_registry.hpp"
#include "softafford/config_error.hpp"
#include "softafford/deformation_model.hpp"
#include "yaml_value.hpp"

namespace softafford {
namespace {

std::shared_ptr<DeformationModel> createFem(const std::string& yaml, double context_dt = 0.01) {
  core::PluginRegistry registry({FEM_PLUGIN_DIR}, stderrLogger());
  registry.context().dt = context_dt;
  Value section = core::parseYamlString(yaml, "fem_test.yaml");
  std::vector<Diagnostic> diagnostics;
  registry.validateSection(section, PluginKind::DeformationModel, diagnostics, "");
  if (!diagnostics.empty()) throw ConfigError(diagnostics);
  return registry.create<DeformationModel>(section, PluginKind::DeformationModel);
}

const char* kSheet = R"(plugin: fem
mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.02}
fixed: {box: {min: [-1, -1], max: [1, 0.001]}}
material: corotational
youngs_modulus: 5000
poisson_ratio: 0.3
thickness: 0.002
dt: 0.02
loads:
  - nodes: {box: {min: [-1, 0.099], max: [1, 1]}}
    total_force: [0, 0.05]
)";

std::string errorOf(const std::string& yaml) {
  try {
    createFem(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(FemPlugin, BuildsTheConfiguredModel) {
  const auto model = createFem(kSheet);
  EXPECT_EQ(model->nodeCount(), 36);
  EXPECT_DOUBLE_EQ(model->timeStep(), 0.02);
  EXPECT_EQ(model->fixedNodes().size(), 6u);
  model->setContacts({});
  const SolveReport r = model->solveStatic(Vector());
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.method, "newton");
  // The top edge is pulled up: 0.05 N on a 0.1 x 0.002 m section of a 5 kPa sheet, strain of
  // order 0.05 / (0.1 * 0.002 * 5000) = 5%.
  const double top_uy = model->positions()(2 * 35 + 1) - model->mesh().rest(2 * 35 + 1);
  EXPECT_GT(top_uy, 0.002);
  EXPECT_LT(top_uy, 0.01);
}

TEST(FemPlugin, TimeStepDefaultsToThePipelinePeriod) {
  std::string yaml = kSheet;
  yaml.replace(yaml.find("dt: 0.02\n"), 9, "");
  EXPECT_DOUBLE_EQ(createFem(yaml, 0.05)->timeStep(), 0.05);
}

TEST(FemPlugin, BadConfigurationsGiveLocatedErrors) {
  std::string yaml = kSheet;
  EXPECT_NE(errorOf(yaml + "gravity: [0, 0, -9.81]\n").find("gravity"), std::string::npos);
  EXPECT_NE(errorOf(yaml + "gravity: [0, 0, -9.81]\n").find("fem_test.yaml:"), std::string::npos);
  std::string two = yaml;
  two.replace(two.find("    total_force"), 0, "    force: [0, 1]\n");
  EXPECT_NE(errorOf(two).find("exactly one of force, traction or total_force"), std::string::npos)
      << errorOf(two);
  std::string interior = yaml;
  interior.replace(interior.find("[-1, 0.099], max: [1, 1]"), 24,
                   "[0.03, 0.03], max: [0.05, 0.05]");
  EXPECT_NE(errorOf(interior).find("no boundary edge"), std::string::npos) << errorOf(interior);
  std::string law = yaml;
  law.replace(law.find("corotational"), 12, "hooke");
  EXPECT_NE(errorOf(law).find("material"), std::string::npos) << errorOf(law);
  std::string nu = yaml;
  nu.replace(nu.find("poisson_ratio: 0.3"), 18, "poisson_ratio: 0.5");
  EXPECT_NE(errorOf(nu).find("poisson_ratio"), std::string::npos) << errorOf(nu);
  EXPECT_NE(errorOf("plugin: fem\nmesh: {generate: rectangle_surface, size: [0.1, 0.1], "
                    "spacing: 0.05}\n")
                .find("not supported"),
            std::string::npos);
}

}  // namespace
}  // namespace softafford
