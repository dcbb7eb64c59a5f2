// softafford::testing::PluginLoader and validatedSection: plugins by name from YAML snippets,
// found next to libsoftafford_testing (here the build tree's plugin folder), validated as in a
// pipeline, with errors located in the snippet.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <softafford/config_error.hpp>
#include <softafford/controller.hpp>
#include <softafford/deformation_model.hpp>
#include <softafford/feature_descriptor.hpp>
#include <softafford/simulated_world.hpp>
#include <softafford/testing/plugin_loader.hpp>

namespace softafford::testing {
namespace {

std::string configErrorOf(const std::function<void()>& body) {
  try {
    body();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return {};
}

TEST(PluginLoader, FindsTheInstalledPluginsNextToItsLibrary) {
  PluginLoader plugins;
  ASSERT_FALSE(plugins.searchPath().empty());
  EXPECT_EQ(std::filesystem::path(plugins.searchPath().back()),
            std::filesystem::weakly_canonical(BUILD_PLUGIN_DIR));
  const auto names = plugins.availableNames();
  for (const char* name : {"pd", "distance", "jacobian_transpose", "sim_tissue"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
}

TEST(PluginLoader, GivenDirectoriesComeFirst) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  PluginLoader plugins({dir});
  EXPECT_EQ(plugins.searchPath().front(), std::filesystem::weakly_canonical(dir).string());
}

// The distance of markers (0, 0) and (3, 4) is 5 m; defaults are filled in (target_factor 1).
TEST(PluginLoader, CreatesAFeatureByNameWithItsDefaults) {
  PluginLoader plugins;
  const Value section =
      plugins.section("plugin: distance\nmarkers: [0, 1]\n", PluginKind::FeatureDescriptor);
  EXPECT_DOUBLE_EQ(section.getReal("target_factor"), 1.0);
  auto feature = plugins.create<FeatureDescriptor>("plugin: distance\nmarkers: [0, 1]\n");
  feature->configure(2, 2);
  Vector s(4);
  s << 0, 0, 3, 4;
  feature->setReference(s);
  EXPECT_DOUBLE_EQ(feature->target()[0], 5.0);
  EXPECT_DOUBLE_EQ(feature->value(s)[0], 5.0);
}

// An indented raw-string snippet works as well; the model is built from its mesh.
TEST(PluginLoader, CreatesAModelFromAnIndentedSnippet) {
  PluginLoader plugins;
  auto model = plugins.create<DeformationModel>(R"(
    plugin: pd
    mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
    fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  )");
  EXPECT_EQ(model->nodeCount(), 121);
  EXPECT_EQ(model->fixedNodes().size(), 11u);
}

// Nested plugin sections are validated and created through the loader (a world's model).
TEST(PluginLoader, CreatesNestedPluginSections) {
  PluginLoader plugins;
  auto world = plugins.create<SimulatedWorld>(R"(
    plugin: sim_tissue
    model:
      plugin: pd
      mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
      fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  )",
                                              "world");
  EXPECT_NE(world, nullptr);
}

TEST(PluginLoader, AnUnknownKeyIsLocatedInTheSnippet) {
  PluginLoader plugins;
  const std::string what = configErrorOf([&] {
    plugins.create<FeatureDescriptor>("plugin: distance\nmarkers: [0, 1]\nfactor: 1.1\n",
                                      "features[0]");
  });
  EXPECT_NE(what.find("snippet.yaml:3:1: error: features[0].factor (distance): unknown key "
                      "'factor'; did you mean 'target_factor'?"),
            std::string::npos)
      << what;
}

TEST(PluginLoader, AWrongKindIsAConfigError) {
  PluginLoader plugins;
  const std::string what = configErrorOf(
      [&] { plugins.create<Controller>("plugin: distance\nmarkers: [0, 1]\n", "controller"); });
  EXPECT_NE(what.find("snippet.yaml:1:9: error: controller.plugin (distance): expected a "
                      "controller plugin, but 'distance' is a feature plugin"),
            std::string::npos)
      << what;
}

TEST(PluginLoader, AnUnknownPluginNamesTheSearchPath) {
  PluginLoader plugins;
  const std::string what =
      configErrorOf([&] { plugins.create<Controller>("plugin: jacobian_transpos\n"); });
  EXPECT_NE(what.find("plugin 'jacobian_transpos' not found; searched: "), std::string::npos)
      << what;
  EXPECT_NE(what.find("(did you mean 'jacobian_transpose'?)"), std::string::npos) << what;
}

// The factory's own ConfigError (a check the schema cannot express) keeps its location.
TEST(PluginLoader, AFactoryErrorKeepsItsLocation) {
  PluginLoader plugins;
  const std::string what = configErrorOf([&] {
    plugins.create<FeatureDescriptor>(
        "plugin: distance\nmarkers: [0, 1]\ntarget: 0.1\ntarget_factor: 1.2\n");
  });
  EXPECT_NE(what.find("snippet.yaml:"), std::string::npos) << what;
  EXPECT_NE(what.find("(distance)"), std::string::npos) << what;
}

TEST(ValidatedSection, FillsDefaultsAndReportsEveryProblem) {
  ParameterSchema schema;
  schema.real("gain").defaultValue(2.0).greaterThan(0.0);
  schema.integer("horizon").defaultValue(5).min(1);
  const Value section = validatedSection(schema, "gain: 3.0\n", "mine", "controller");
  EXPECT_DOUBLE_EQ(section.getReal("gain"), 3.0);
  EXPECT_EQ(section.getInt("horizon"), 5);
  EXPECT_NO_THROW(validatedSection(schema, "plugin: mine\n", "mine"));
  const std::string what = configErrorOf(
      [&] { validatedSection(schema, "gain: -1.0\nhorizon: 0\n", "mine", "controller"); });
  EXPECT_NE(what.find("snippet.yaml:1:7: error: controller.gain (mine)"), std::string::npos)
      << what;
  EXPECT_NE(what.find("snippet.yaml:2:10: error: controller.horizon (mine)"), std::string::npos)
      << what;
}

TEST(ParseYaml, MalformedTextIsAConfigErrorAtItsLine) {
  const std::string what = configErrorOf([] { parseYaml("a: 1\nb: [1, 2\n", "mine.yaml"); });
  EXPECT_NE(what.find("mine.yaml:"), std::string::npos) << what;
}

}  // namespace
}  // namespace softafford::testing
