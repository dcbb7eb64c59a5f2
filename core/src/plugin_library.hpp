// One loaded plugin shared library and its checked descriptor.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "softafford/plugin.hpp"

namespace softafford::core {

/// A plugin file that cannot be used; the message names the file and the reason.
class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Keeps the library loaded for as long as any instance created from it lives (instances
/// hold a shared_ptr to it). Never dlclose'd while in use.
class PluginLibrary {
 public:
  /// Opens `path` with RTLD_NOW | RTLD_LOCAL and checks, in order: the entry point
  /// `softafford_plugin_v1` exists, that it comes from this file (dladdr), the ABI version,
  /// the descriptor size, the toolchain, the kind and the callbacks. Throws PluginLoadError.
  static std::shared_ptr<PluginLibrary> open(const std::string& path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::string& path() const { return path_; }
  const PluginDescriptor& descriptor() const { return *descriptor_; }
  std::string name() const { return descriptor_->name; }
  PluginKind kind() const { return static_cast<PluginKind>(descriptor_->kind); }
  const ParameterSchema& schema() const { return *descriptor_->schema(); }

  /// Calls the plugin's factory: an instance of `Interface`, which must be the interface of
  /// this library's kind (else PluginLoadError). The instance holds `library`, so the library
  /// stays loaded while it lives. Returns null and fills `error` when the factory fails.
  /// The descriptor's C callbacks pass the instance as void*; this is the one place that
  /// types it, after the kind check.
  template <PluginInterface Interface>
  static std::shared_ptr<Interface> create(const std::shared_ptr<PluginLibrary>& library,
                                           const Value& params, const PluginContext& context,
                                           PluginError& error) {
    if (library->kind() != pluginKindOf<Interface>) {
      throw PluginLoadError(library->path() + ": plugin '" + library->name() + "' is a " +
                            pluginKindName(library->kind()) + " plugin, not a " +
                            pluginKindName(pluginKindOf<Interface>) + " plugin");
    }
    void* instance = library->descriptor_->create(&params, &context, &error);
    if (!instance) return nullptr;
    auto destroy = library->descriptor_->destroy;
    return std::shared_ptr<Interface>(static_cast<Interface*>(instance),
                                      [library, destroy](Interface* p) { destroy(p); });
  }

 private:
  PluginLibrary(std::string path, void* handle, const PluginDescriptor* descriptor);
  std::string path_;
  void* handle_ = nullptr;
  const PluginDescriptor* descriptor_ = nullptr;
};

}  // namespace softafford::core
