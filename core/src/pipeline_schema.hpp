// The schema of a pipeline file's top level.
#pragma once

#include <memory>

#include "softafford/parameter_schema.hpp"

namespace softafford::core {

/// Top-level keys (fixed, so users and tools can rely on them): name, seed, dt, max_steps,
/// stop, model, world | sensor + actuators, contacts, markers, features, controller,
/// affordance, output. Plugin sections are validated against their plugins' schemas.
std::shared_ptr<const ParameterSchema> pipelineSchema();

/// Keys the core reads inside the `controller:` section besides the plugin's own:
/// max_action_norm (m per contact per step) and strain_limit {measure, min, max}.
std::shared_ptr<const ParameterSchema> controllerLimitsSchema();
/// Keys the core reads inside a `world:` or `sensor:` section: sensor_timeout (s).
std::shared_ptr<const ParameterSchema> sensorCoreSchema();
/// Keys the core reads inside each `actuators:` entry: contacts (indices into `contacts:`).
std::shared_ptr<const ParameterSchema> actuatorCoreSchema();

}  // namespace softafford::core
