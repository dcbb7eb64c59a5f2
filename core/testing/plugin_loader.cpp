// softafford::testing::PluginLoader: the core's plugin registry and YAML reader behind a
// small interface for plugin authors' unit tests (libsoftafford_testing.so).
#include "softafford/testing/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "plugin_registry.hpp"
#include "softafford/actuator.hpp"
#include "softafford/affordance_metric.hpp"
#include "softafford/config_error.hpp"
#include "softafford/controller.hpp"
#include "softafford/deformation_model.hpp"
#include "softafford/feature_descriptor.hpp"
#include "softafford/sensor_source.hpp"
#include "softafford/simulated_world.hpp"
#include "yaml_value.hpp"

namespace fs = std::filesystem;

namespace softafford::testing {
namespace {

/// Warnings and errors to stderr; the loader's "loaded ..." notes are dropped.
class QuietLogger : public Logger {
 public:
  void log(LogLevel level, const std::string& source, const std::string& message) override {
    if (level == LogLevel::Warning || level == LogLevel::Error)
      std::fprintf(stderr, "[%s] %s\n", source.c_str(), message.c_str());
  }
};

/// <libdir>/softafford/plugins, <libdir> being where this library is (the install prefix's
/// or the build tree's lib folder: both hold the plugins in the same place).
std::string installedPluginDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&installedPluginDir), &info) == 0 || !info.dli_fname)
    return {};
  return (fs::path(info.dli_fname).parent_path() / SOFTAFFORD_PLUGIN_DIR_FROM_LIBDIR)
      .lexically_normal()
      .string();
}

/// `directories`, SOFTAFFORD_PLUGIN_PATH, then the installed plugins: absolute, normalised,
/// repeats dropped (as PluginRegistry::defaultSearchPath does for the CLI, whose last entry,
/// next to the running executable, means nothing for a test executable).
std::vector<std::string> searchPathFor(std::vector<std::string> directories) {
  if (const char* env = std::getenv("SOFTAFFORD_PLUGIN_PATH")) directories.emplace_back(env);
  directories.push_back(installedPluginDir());
  std::vector<std::string> path;
  for (const auto& entry : directories) {
    std::stringstream parts(entry);
    for (std::string dir; std::getline(parts, dir, ':');) {
      if (dir.empty()) continue;
      std::error_code ec;
      const fs::path absolute = fs::weakly_canonical(fs::absolute(dir, ec), ec);
      if (!ec) dir = absolute.string();
      if (std::find(path.begin(), path.end(), dir) == path.end()) path.push_back(dir);
    }
  }
  return path;
}

/// Parses a snippet and assigns its key paths under `key_path`.
Value parseSection(const std::string& yaml, const std::string& key_path) {
  Value section = parseYaml(yaml);
  section.assignPaths(key_path);
  return section;
}

}  // namespace

Value parseYaml(const std::string& yaml, const std::string& source_name) {
  return core::parseYamlString(yaml, source_name);
}

Value validatedSection(const ParameterSchema& schema, const std::string& yaml,
                       const std::string& plugin_name, const std::string& key_path) {
  Value section = parseSection(yaml, key_path);
  ParameterSchema with_plugin = schema;
  with_plugin.allowKey("plugin");
  std::vector<Diagnostic> diagnostics;
  with_plugin.validate(section, plugin_name, diagnostics, fs::current_path().string());
  if (!diagnostics.empty()) throw ConfigError(diagnostics);
  return section;
}

struct PluginLoader::Impl {
  explicit Impl(std::vector<std::string> directories)
      : registry(searchPathFor(std::move(directories)), logger) {
    registry.context().config_dir = fs::current_path().string();
  }
  QuietLogger logger;
  core::PluginRegistry registry;
};

PluginLoader::PluginLoader(std::vector<std::string> directories)
    : impl_(std::make_unique<Impl>(std::move(directories))) {}

PluginLoader::~PluginLoader() = default;

const std::vector<std::string>& PluginLoader::searchPath() const {
  return impl_->registry.searchPath();
}

std::vector<std::string> PluginLoader::availableNames() const {
  return impl_->registry.availableNames();
}

PluginContext& PluginLoader::context() {
  return impl_->registry.context();
}

Value PluginLoader::section(const std::string& yaml, PluginKind kind, const std::string& key_path) {
  Value section = parseSection(yaml, key_path);
  std::vector<Diagnostic> diagnostics;
  impl_->registry.validateSection(section, kind, diagnostics, context().config_dir);
  if (!diagnostics.empty()) throw ConfigError(diagnostics);
  return section;
}

// One instantiation per kind (SOFTAFFORD_PLUGIN_KINDS), each typed by the registry.
#define SOFTAFFORD_TESTING_CREATE(INTERFACE, ID, NAME)                                          \
  template <>                                                                                   \
  std::shared_ptr<INTERFACE> PluginLoader::create<INTERFACE>(const std::string& yaml,           \
                                                             const std::string& key_path) {     \
    return impl_->registry.create<INTERFACE>(section(yaml, pluginKindOf<INTERFACE>, key_path)); \
  }
SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_TESTING_CREATE)
#undef SOFTAFFORD_TESTING_CREATE

}  // namespace softafford::testing
