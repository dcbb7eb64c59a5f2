// What a plugin factory is given besides its parameters.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "softafford/log.hpp"
#include "softafford/plugin_kind.hpp"
#include "softafford/value.hpp"

namespace softafford {

/// Creates plugins from validated sections {plugin: NAME, ...}; lets a plugin own others
/// (a simulated world owns its own DeformationModel). Implemented by the core.
class PluginFactory {
 public:
  virtual ~PluginFactory() = default;
  /// The plugin of `section` as its interface, e.g. `factory->create<DeformationModel>(s)`.
  /// Never null; the object keeps the plugin's library loaded. Throws ConfigError (the
  /// section names a plugin of another kind, a plugin that cannot be loaded, or its factory
  /// rejects the parameters) or RuntimeFault.
  template <PluginInterface Interface>
  std::shared_ptr<Interface> create(const Value& section) {
    return createPlugin(section, PluginKindTag<Interface>{});
  }

 protected:
  /// One typed factory per kind of plugin_kind.hpp's table; called through create().
#define SOFTAFFORD_DETAIL_FACTORY_METHOD(INTERFACE, ID, NAME)           \
  virtual std::shared_ptr<INTERFACE> createPlugin(const Value& section, \
                                                  PluginKindTag<INTERFACE>) = 0;
  SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_DETAIL_FACTORY_METHOD)
#undef SOFTAFFORD_DETAIL_FACTORY_METHOD
};

/// Run-wide facts given to every factory.
struct PluginContext {
  double dt = 0.01;  ///< control period of the pipeline, s
  /// The pipeline's `dt` entry as written (its FILE:LINE:COL), so that a plugin which takes
  /// its time step from `dt` can report an impossible one there: `dt_entry.error(...)`.
  /// Empty (no location) in bare unit tests.
  Value dt_entry;
  std::uint64_t seed = 0;            ///< the pipeline's seed; derive all randomness from it
  std::string config_dir;            ///< folder of the pipeline file (for relative paths)
  std::string plugin_name;           ///< the name this plugin was loaded as
  Logger* logger = &stderrLogger();  ///< never null
  PluginFactory* factory = nullptr;  ///< for nested plugin sections; null in bare unit tests
};

}  // namespace softafford
