// Which configured value makes the PD step matrix M/dt^2 + L impossible to factorise, so
// that the failure is a configuration error at that value rather than a runtime fault.
#pragma once

#include "pd_settings.hpp"
#include "pd_system.hpp"
#include "softafford/mesh.hpp"
#include "softafford/value.hpp"

namespace softafford::pd {

/// A ConfigError for `failure` while building the model of `params`: it states the inertia
/// and stiffness scales, and is anchored at the value furthest outside its physical range
/// (density, dt, the mesh's element size, youngs_modulus), or at the model's mesh when every
/// value is plausible (the combination is then to blame, and the message says so).
ConfigError stepMatrixConfigError(const Value& params, const Value& pipeline_dt, const Mesh& mesh,
                                  const PdSettings& settings, const StepMatrixError& failure,
                                  const std::string& plugin);

}  // namespace softafford::pd
