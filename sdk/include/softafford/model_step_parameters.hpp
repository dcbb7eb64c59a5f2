// The time step and gravity of a deformation model plugin: one declaration, one default.
//
//   addTimeStepParameter(schema);   // dt: optional, s, > 0; default the pipeline's dt
//   addGravityParameter(schema);    // gravity: optional, m/s^2, d components; default zero
//   const double dt = readTimeStep(params, context, "pd");
//   const Vector g = readGravity(params, mesh.dimension, "pd");
#pragma once

#include <string>

#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/types.hpp"
#include "softafford/value.hpp"

namespace softafford {

/// Declares `dt` (s, optional, > 0): the time step of step(); absent, the pipeline's dt.
void addTimeStepParameter(ParameterSchema& schema);
/// Declares `gravity` (m/s^2, optional, 2 or 3 numbers): absent, no gravity.
void addGravityParameter(ParameterSchema& schema);

/// The model's time step, s: `dt` if given, else the pipeline's (context.dt). Throws
/// ConfigError at `dt` (naming `plugin`) unless it is > 0 (only an unvalidated section or a
/// bare unit test's context can give one that is not).
double readTimeStep(const Value& params, const PluginContext& context, const std::string& plugin);

/// Gravity, m/s^2, `dimension` components (zero if `gravity` is absent). Throws ConfigError
/// at `gravity` (naming `plugin`) if it has another number of components.
Vector readGravity(const Value& params, int dimension, const std::string& plugin);

}  // namespace softafford
