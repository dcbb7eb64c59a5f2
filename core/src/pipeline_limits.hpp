// The pipeline's `limits:` section: the bounds the core enforces and hands to the plugins.
//
//   limits:
//     max_action_norm: 2.0e-4   # m per contact per step (optional if max_speed is given)
//     max_speed: 0.02           # m/s per contact (optional if max_action_norm is given)
//     strain_limit: {measure: area_ratio, min: 0.0, max: 1.4}   # optional
//     sensor_timeout: 0.5       # s (default 0.5)
//
// At least one of max_action_norm and max_speed is required. The per-step bound on each
// contact's displacement is min(max_action_norm, max_speed * dt) of those given: the safety
// filter clamps every action to it, and controllers get it as ControlLimits::max_action_norm.
#pragma once

#include <memory>
#include <vector>

#include "softafford/config_error.hpp"
#include "softafford/controller.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

/// The schema of the `limits:` section.
std::shared_ptr<const ParameterSchema> limitsSchema();

/// Checks what the schema cannot (the root already validated): a bound on the action is
/// given, the per-step bound is finite and positive, strain_limit has min < max.
void checkLimits(const Value& root, std::vector<Diagnostic>& out);

/// The limits handed to the controller: the per-step bound (m) and the strain bounds.
ControlLimits readControlLimits(const Value& root);
/// limits.sensor_timeout (s); the core's stale-sensor check reads it, no plugin does.
double readSensorTimeout(const Value& root);

}  // namespace softafford::core
