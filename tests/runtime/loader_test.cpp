// The plugin loader refuses broken plugins with clear messages, and the registry's search
// path is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cli_runner.hpp"
#include "plugin_registry.hpp"

namespace softafford {
namespace {

using core::PluginLibrary;
using core::PluginLoadError;
using core::PluginRegistry;

std::string loadError(const std::string& path) {
  try {
    PluginLibrary::open(path);
  } catch (const PluginLoadError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(Loader, LoadsAValidPlugin) {
  auto library = PluginLibrary::open(std::string(TEST_PLUGIN_DIR) + "/softafford_test_feature.so");
  EXPECT_EQ(library->name(), "test_feature");
  EXPECT_EQ(library->kind(), PluginKind::FeatureDescriptor);
  EXPECT_EQ(library->descriptor().abi_version, kAbiVersion);
  EXPECT_NE(library->schema().find("offset"), nullptr);
}

TEST(Loader, RefusesAbiMismatchNamingBothVersions) {
  const std::string file = std::string(BAD_PLUGIN_DIR) + "/abi/softafford_badabi.so";
  const std::string message = loadError(file);
  EXPECT_NE(message.find("ABI version 999"), std::string::npos) << message;
  EXPECT_NE(message.find("ABI version " + std::to_string(kAbiVersion)), std::string::npos)
      << message;
  EXPECT_NE(message.find(file), std::string::npos) << message;
}

TEST(Loader, RefusesMissingEntryPoint) {
  const std::string message =
      loadError(std::string(BAD_PLUGIN_DIR) + "/noentry/softafford_noentry.so");
  EXPECT_NE(message.find("no entry point 'softafford_plugin_v1'"), std::string::npos) << message;
}

TEST(Loader, RefusesEntryPointFromADependency) {
  const std::string message =
      loadError(std::string(BAD_PLUGIN_DIR) + "/borrowed/softafford_borrowed.so");
  EXPECT_NE(message.find("resolves to another library"), std::string::npos) << message;
  EXPECT_NE(message.find("libsoftafford_test_entry_provider"), std::string::npos) << message;
}

TEST(Loader, RefusesAFileThatIsNotASharedLibrary) {
  const std::string message =
      loadError(std::string(BAD_PLUGIN_DIR) + "/notalib/softafford_notalib.so");
  EXPECT_NE(message.find("cannot load plugin"), std::string::npos) << message;
  // dlerror's own text is included.
  EXPECT_NE(message.find("softafford_notalib.so:"), std::string::npos) << message;
}

TEST(Registry, RefusesDescriptorNameThatDiffersFromFile) {
  PluginRegistry registry({std::string(BAD_PLUGIN_DIR) + "/wrongname"}, stderrLogger());
  try {
    registry.load("wrongname");
    FAIL() << "loaded";
  } catch (const PluginLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("descriptor says 'other_name'"), std::string::npos);
  }
}

TEST(Registry, TheNameADescriptorDeclaresIsMissingWithTheReason) {
  // A pipeline asks for `other_name`, the name the descriptor declares: the error says which
  // file declares it and why it is not found under that name.
  PluginRegistry registry({std::string(BAD_PLUGIN_DIR) + "/wrongname"}, stderrLogger());
  try {
    registry.load("other_name");
    FAIL() << "loaded";
  } catch (const PluginLoadError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("plugin 'other_name' not found"), std::string::npos) << message;
    EXPECT_NE(message.find("wrongname/softafford_wrongname.so declares plugin 'other_name' in "
                           "its descriptor, but a plugin NAME is loaded from the file "
                           "softafford_NAME.so (this file is found as 'wrongname'): rename it "
                           "to softafford_other_name.so"),
              std::string::npos)
        << message;
  }
  // Through `validate`, at the pipeline's `plugin:` key.
  const std::string file = test::freshDir("misnamed") + "/pipeline.yaml";
  std::string text = test::readFile(std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml");
  text.replace(text.find("plugin: test_feature"), 20, "plugin: other_name");
  test::writeFile(file, text);
  const test::CliResult r =
      test::runCli({"validate", file, "--plugin-path", TEST_PLUGIN_DIR, "--plugin-path",
                    std::string(BAD_PLUGIN_DIR) + "/wrongname"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("declares plugin 'other_name' in its descriptor"), std::string::npos)
      << r.err;
}

TEST(Registry, DuplicateNamesAreAnErrorNamingBothFiles) {
  const std::string a = test::freshDir("dup-a"), b = test::freshDir("dup-b");
  const std::string source = std::string(TEST_PLUGIN_DIR) + "/softafford_test_feature.so";
  std::filesystem::copy_file(source, a + "/softafford_test_feature.so");
  std::filesystem::copy_file(source, b + "/softafford_test_feature.so");
  PluginRegistry registry({a, b}, stderrLogger());
  try {
    registry.load("test_feature");
    FAIL() << "loaded";
  } catch (const PluginLoadError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(a + "/softafford_test_feature.so"), std::string::npos) << message;
    EXPECT_NE(message.find(b + "/softafford_test_feature.so"), std::string::npos) << message;
  }
}

TEST(Registry, NotFoundListsDirectoriesAndAvailableNames) {
  const std::string empty = test::freshDir("empty");
  PluginRegistry registry({empty, TEST_PLUGIN_DIR}, stderrLogger());
  try {
    registry.load("no_such_plugin");
    FAIL() << "loaded";
  } catch (const PluginLoadError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(empty), std::string::npos) << message;
    EXPECT_NE(message.find(TEST_PLUGIN_DIR), std::string::npos) << message;
    EXPECT_NE(message.find("test_controller"), std::string::npos) << message;
  }
}

TEST(Registry, SearchPathOrderIsCliThenEnvironmentThenExecutable) {
  ::setenv("SOFTAFFORD_PLUGIN_PATH", "/env/one:/env/two", 1);
  const auto path = PluginRegistry::defaultSearchPath({"/cli/a:/cli/b", "/cli/c"});
  ::unsetenv("SOFTAFFORD_PLUGIN_PATH");
  ASSERT_GE(path.size(), 6u);
  EXPECT_EQ(path[0], "/cli/a");
  EXPECT_EQ(path[1], "/cli/b");
  EXPECT_EQ(path[2], "/cli/c");
  EXPECT_EQ(path[3], "/env/one");
  EXPECT_EQ(path[4], "/env/two");
  EXPECT_EQ(path.back(), PluginRegistry::executablePluginDir());
  for (const auto& dir : path) EXPECT_NE(dir, ".");
}

TEST(Registry, InstancesKeepTheirLibraryLoaded) {
  std::shared_ptr<FeatureDescriptor> feature;
  {
    PluginRegistry registry({TEST_PLUGIN_DIR}, stderrLogger());
    Value section = Value::map();
    section.set("plugin", Value::string("test_feature"));
    section.set("offset", Value::reals({0.0, 0.0}));
    section.set("expect_markers", Value::integer(-1));
    feature = registry.create<FeatureDescriptor>(section, PluginKind::FeatureDescriptor);
  }  // registry gone; the library must stay loaded through the instance
  feature->configure(2, 1);
  EXPECT_EQ(feature->size(), 2);
  EXPECT_DOUBLE_EQ(feature->value(Vector::Constant(2, 0.5))[1], 0.5);
}

TEST(Cli, PluginsListsKindsAndRefusesBrokenOnesClearly) {
  auto listed = test::runCli({"plugins", "--plugin-path", TEST_PLUGIN_DIR});
  EXPECT_EQ(listed.status, 0) << listed.err;
  EXPECT_NE(listed.out.find("test_model"), std::string::npos);
  EXPECT_NE(listed.out.find("model"), std::string::npos);
  auto json = test::runCli({"plugins", "--json", "--plugin-path", TEST_PLUGIN_DIR});
  EXPECT_EQ(json.status, 0);
  YAML::Node doc = YAML::Load(json.out);
  bool found = false;
  for (const auto& p : doc["plugins"])
    if (p["name"].as<std::string>() == "test_world") {
      found = true;
      EXPECT_EQ(p["kind"].as<std::string>(), "world");
    }
  EXPECT_TRUE(found);
  auto bad =
      test::runCli({"plugins", "badabi", "--plugin-path", std::string(BAD_PLUGIN_DIR) + "/abi"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("ABI version 999"), std::string::npos) << bad.err;
  auto described = test::runCli({"plugins", "test_controller", "--plugin-path", TEST_PLUGIN_DIR});
  EXPECT_EQ(described.status, 0);
  EXPECT_NE(described.out.find("gain"), std::string::npos);
  EXPECT_NE(described.out.find("default 0.5"), std::string::npos) << described.out;
}

TEST(Cli, PluginsNameShowsTheKeysTheCoreReadsForItsKindAndWhereTheyLive) {
  auto describe = [](const std::string& name) {
    auto r = test::runCli({"plugins", name, "--plugin-path", TEST_PLUGIN_DIR});
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
  };
  const std::string controller = describe("test_controller");
  for (const char* key : {"limits.max_action_norm", "limits.max_speed", "limits.strain_limit"})
    EXPECT_NE(controller.find(key), std::string::npos) << key << "\n" << controller;
  EXPECT_NE(controller.find("ControlInput::limits.max_action_norm"), std::string::npos);
  EXPECT_NE(describe("test_world").find("limits.sensor_timeout"), std::string::npos);
  EXPECT_NE(describe("test_sensor").find("limits.sensor_timeout"), std::string::npos);
  EXPECT_NE(describe("test_actuator").find("actuator_contacts"), std::string::npos);
  EXPECT_EQ(describe("test_feature").find("core keys"), std::string::npos);  // none for features
  auto json =
      test::runCli({"plugins", "test_controller", "--json", "--plugin-path", TEST_PLUGIN_DIR});
  ASSERT_EQ(json.status, 0) << json.err;
  YAML::Node doc = YAML::Load(json.out);
  std::vector<std::string> names;
  for (const auto& key : doc["core_keys"]) names.push_back(key["name"].as<std::string>());
  EXPECT_EQ(names, (std::vector<std::string>{"limits.max_action_norm", "limits.max_speed",
                                             "limits.strain_limit"}));
  EXPECT_EQ(doc["core_keys"][1]["unit"].as<std::string>(), "m/s");
  EXPECT_EQ(doc["core_keys"][1]["formerly_in_section"].as<std::string>(), "max_speed");
}

}  // namespace
}  // namespace softafford

namespace softafford {
namespace {

TEST(Registry, RelativeAndAbsoluteSpellingsOfOneDirectoryAreOneEntry) {
  const std::string dir = core::PluginRegistry::executablePluginDir();
  const std::string relative = std::filesystem::relative(dir).string();
  const auto path = core::PluginRegistry::defaultSearchPath({relative, dir + "/."});
  EXPECT_EQ(std::count(path.begin(), path.end(), dir), 1) << relative;
  EXPECT_EQ(path.size(), 1u + (std::getenv("SOFTAFFORD_PLUGIN_PATH") ? 1u : 0u));
}

}  // namespace
}  // namespace softafford
