// What a plugin factory is given besides its parameters.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "softafford/log.hpp"
#include "softafford/plugin_kind.hpp"
#include "softafford/value.hpp"

namespace softafford {

class DeformationModel;
class FeatureDescriptor;
class AffordanceMetric;
class Controller;
class SensorSource;
class Actuator;
class SimulatedWorld;

/// Creates plugins from validated sections {plugin: NAME, ...}; lets a plugin own others
/// (a simulated world owns its own DeformationModel). Implemented by the core.
class PluginFactory {
 public:
  virtual ~PluginFactory() = default;
  /// Returns an object of interface `kind`, as void* typed by the helper below. The
  /// returned shared_ptr keeps the plugin's library loaded. Throws ConfigError.
  virtual std::shared_ptr<void> createRaw(const Value& section, PluginKind kind) = 0;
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
