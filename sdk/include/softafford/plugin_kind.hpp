// The kinds of plugin, one per interface.
#pragma once

#include <optional>
#include <string>

namespace softafford {

enum class PluginKind : int {
  DeformationModel = 1,
  FeatureDescriptor = 2,
  AffordanceMetric = 3,
  Controller = 4,
  SensorSource = 5,
  Actuator = 6,
  SimulatedWorld = 7,  ///< a SensorSource and an Actuator at once (see simulated_world.hpp)
};

/// "model", "feature", "affordance", "controller", "sensor", "actuator", "world".
const char* pluginKindName(PluginKind kind);
std::optional<PluginKind> pluginKindFromName(const std::string& name);

}  // namespace softafford
