// Creating plugins by name from YAML snippets, for plugin authors' unit tests.
//
//   #include <softafford/testing/plugin_loader.hpp>      // link SoftAfford::testing
//   softafford::testing::PluginLoader plugins({MY_BUILD_DIR});
//   auto model = plugins.create<softafford::DeformationModel>(R"(
//     plugin: pd
//     mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
//     fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
//   )");
//   auto mine = plugins.create<softafford::Controller>("plugin: my_controller\ngain: 2.0");
//
// Plugins are found as `softafford run` finds them, in order: the directories given to the
// constructor (your build folder), then SOFTAFFORD_PLUGIN_PATH (':'-separated), then the
// plugins installed with this SoftAfford (<libdir>/softafford/plugins, found from where
// libsoftafford_testing.so is: an install prefix or the build tree). Each library is checked
// (ABI, toolchain, kind) as the core checks it.
//
// A snippet is one plugin section: `plugin: NAME` and its keys. It is validated against
// NAME's schema exactly as in a pipeline (unknown keys, types, bounds; defaults filled in;
// Path values resolved against context().config_dir); nested plugin sections (a world's
// `model:`) are validated and created too. Every problem is a ConfigError located in the
// snippet (`snippet.yaml:LINE:COL: error: <key_path>.<key> (NAME): ...`). Keys the core adds
// to a pipeline's section (the limits) are not accepted here: pass them in ControlInput.
//
// Library: libsoftafford_testing.so (CMake target SoftAfford::testing), installed with the
// SDK; it links the core's YAML reader and plugin loader, so your test needs neither.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/plugin_kind.hpp"
#include "softafford/value.hpp"

namespace softafford::testing {

/// Parses YAML text whose top level is a map into a Value with a FILE:LINE:COL location on
/// every value (`source_name` is the FILE); throws ConfigError for malformed YAML.
Value parseYaml(const std::string& yaml, const std::string& source_name = "snippet.yaml");

/// Parses `yaml` and validates it against `schema` as the core validates a plugin section
/// (`plugin:` is allowed and ignored), with diagnostics named `plugin_name` and key paths
/// under `key_path` ("controller", "features[0]"). Returns the section with defaults filled
/// in, ready for `Class(section, context)`; throws ConfigError listing every problem.
Value validatedSection(const ParameterSchema& schema, const std::string& yaml,
                       const std::string& plugin_name, const std::string& key_path = "section");

class PluginLoader {
 public:
  /// `directories` are searched first (e.g. the build folder of the plugin under test).
  explicit PluginLoader(std::vector<std::string> directories = {});
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  /// The directories searched, in order (absolute).
  const std::vector<std::string>& searchPath() const;
  /// Every plugin name found on the search path, sorted.
  std::vector<std::string> availableNames() const;
  /// Run-wide facts given to every factory (dt, seed, config_dir, logger); set them before
  /// create(). Defaults: dt 0.01 s, seed 0, the current directory, warnings to stderr.
  PluginContext& context();

  /// The validated section of `yaml` for a plugin of `kind` (its schema loaded by name).
  Value section(const std::string& yaml, PluginKind kind, const std::string& key_path = "section");
  /// Creates the plugin of `yaml` as `Interface` (DeformationModel, FeatureDescriptor,
  /// Controller, AffordanceMetric, SensorSource, Actuator or SimulatedWorld). The instance
  /// keeps its library loaded and may outlive the loader. Throws ConfigError (located in
  /// the snippet: not found, wrong kind, invalid keys, the factory's own errors) or
  /// RuntimeFault (a factory's other failures).
  template <class Interface>
  std::shared_ptr<Interface> create(const std::string& yaml,
                                    const std::string& key_path = "section");

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The interfaces create() is defined for (in libsoftafford_testing).
#define SOFTAFFORD_TESTING_DECLARE_CREATE(INTERFACE, ID, NAME)                        \
  template <>                                                                         \
  std::shared_ptr<INTERFACE> PluginLoader::create<INTERFACE>(const std::string& yaml, \
                                                             const std::string& key_path);
SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_TESTING_DECLARE_CREATE)
#undef SOFTAFFORD_TESTING_DECLARE_CREATE

}  // namespace softafford::testing
