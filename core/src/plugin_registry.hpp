// Finds plugins on a deterministic search path and creates instances from YAML sections.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plugin_library.hpp"
#include "softafford/plugin_context.hpp"

namespace softafford::core {

/// Search path, in order: each `--plugin-path` entry, then SOFTAFFORD_PLUGIN_PATH
/// (':'-separated), then the plugin directory next to the executable
/// (<exe>/../lib/softafford/plugins, the same in the build tree and an install prefix).
/// Never the current directory implicitly; never recursive. A plugin NAME is the file
/// `softafford_NAME.so` and must declare the same name in its descriptor.
class PluginRegistry : public PluginFactory {
 public:
  PluginRegistry(std::vector<std::string> search_path, Logger& logger);

  /// The default search path for the given --plugin-path entries (each may hold ':').
  static std::vector<std::string> defaultSearchPath(const std::vector<std::string>& cli_paths);
  /// The plugin directory next to the running executable.
  static std::string executablePluginDir();

  const std::vector<std::string>& searchPath() const { return search_path_; }
  /// Every plugin name found on the path, sorted.
  std::vector<std::string> availableNames() const;
  /// Loads (once) the plugin called `name`. Throws PluginLoadError: not found (listing the
  /// directories searched and the available names), two files with that name (naming both),
  /// or a file that fails PluginLibrary's checks.
  std::shared_ptr<PluginLibrary> load(const std::string& name);

  /// Validates a plugin section {plugin: NAME, ...} in place against NAME's schema (kind
  /// checked), appending diagnostics. `check`, when given, runs first on this section (not
  /// on nested ones) with the plugin's schema: the core's own rules for the section (keys it
  /// owns, core_owned_keys.hpp); it may erase keys it reported. Nested plugin sections are
  /// validated recursively.
  using SectionCheck = void (*)(const ParameterSchema& schema, Value& section, PluginKind kind,
                                const std::string& plugin, std::vector<Diagnostic>& out);
  void validateSection(Value& section, PluginKind kind, std::vector<Diagnostic>& out,
                       const std::string& base_dir, SectionCheck check = nullptr);

  /// Creates the plugin of an already validated section as `Interface` (PluginFactory's
  /// create<Interface>(section)). The result keeps its library loaded. Throws ConfigError
  /// (factory diagnostics, or a load or kind error at `plugin:`) or RuntimeFault.
  using PluginFactory::create;
  /// The same, for callers that also name the kind: it must be Interface's kind.
  template <PluginInterface Interface>
  std::shared_ptr<Interface> create(const Value& section, PluginKind kind) {
    if (kind != pluginKindOf<Interface>)
      throw RuntimeFault(std::string("PluginRegistry::create: kind ") + pluginKindName(kind) +
                         " given for a " + pluginKindName(pluginKindOf<Interface>) + " plugin");
    return create<Interface>(section);
  }

  /// Run-wide context copied into every factory call (plugin_name is filled per call).
  PluginContext& context() { return context_; }

 protected:
#define SOFTAFFORD_DETAIL_REGISTRY_METHOD(INTERFACE, ID, NAME) \
  std::shared_ptr<INTERFACE> createPlugin(const Value& section, PluginKindTag<INTERFACE>) override;
  SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_DETAIL_REGISTRY_METHOD)
#undef SOFTAFFORD_DETAIL_REGISTRY_METHOD

 private:
  template <PluginInterface Interface>
  std::shared_ptr<Interface> createAs(const Value& section);
  /// The loaded library of a section's `plugin:` (ConfigError there if it cannot be loaded or
  /// is not of `kind`).
  std::shared_ptr<PluginLibrary> libraryFor(const Value& section, PluginKind kind);
  /// Throws the factory's failure: its ConfigError (anchored in `section`) or a RuntimeFault.
  [[noreturn]] static void throwFactoryError(const PluginError& error, const Value& section,
                                             const PluginLibrary& library);
  std::vector<std::string> filesNamed(const std::string& name) const;
  /// "; FILE declares plugin 'NAME' ..." for every file on the path whose descriptor declares
  /// `name` under another file name (why `name` is not found), else "".
  std::string misnamedFiles(const std::string& name) const;
  std::vector<std::string> search_path_;
  Logger& logger_;
  std::map<std::string, std::shared_ptr<PluginLibrary>> loaded_;
  PluginContext context_;
};

}  // namespace softafford::core
