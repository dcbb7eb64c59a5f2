// The schema of a pipeline file's top level.
#pragma once

#include <memory>

#include "softafford/parameter_schema.hpp"

namespace softafford::core {

/// Top-level keys (fixed, so users and tools can rely on them): name, seed, dt, max_steps,
/// stop, model, world | sensor + actuators (+ actuator_contacts), contacts, markers, features,
/// controller, limits (pipeline_limits.hpp), affordance, output. Plugin sections are validated
/// against their plugins' schemas; the keys the core owns live outside them
/// (core_owned_keys.hpp).
std::shared_ptr<const ParameterSchema> pipelineSchema();

}  // namespace softafford::core
