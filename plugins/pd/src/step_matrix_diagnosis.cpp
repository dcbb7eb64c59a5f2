#include "step_matrix_diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace softafford::pd {
namespace {

struct Suspect {
  const char* what;   ///< how the message names it
  double value;       ///< in SI units
  double low, high;   ///< a physically plausible range, SI
  const Value* host;  ///< the map holding the key (null: anchor at the model)
  const char* key;    ///< the key in `host` (null: `host` is the value itself)

  /// Decades outside [low, high] (0 inside; infinite for 0 or non-finite values).
  double decadesOut() const {
    if (!(value > 0.0) || !std::isfinite(value)) return HUGE_VAL;
    return std::max({0.0, std::log10(low / value), std::log10(value / high)});
  }
};

/// Typical element size: (measure / element)^(1 / element dimension), m.
double elementSize(const Mesh& mesh) {
  if (mesh.elementCount() == 0) return 0.0;
  double total = 0.0;
  for (int e = 0; e < mesh.elementCount(); ++e) total += std::abs(mesh.elementMeasure(e));
  const int k = mesh.element_type == ElementType::Triangle ? 2 : 3;
  return std::pow(total / mesh.elementCount(), 1.0 / k);
}

}  // namespace

ConfigError stepMatrixConfigError(const Value& params, const Value& pipeline_dt, const Mesh& mesh,
                                  const PdSettings& settings, const StepMatrixError& failure,
                                  const std::string& plugin) {
  const Value* mesh_section = params.find("mesh");
  const char* mesh_key = "mesh";
  const Value* mesh_host = &params;
  if (mesh_section && mesh_section->isMap()) {
    for (const char* key : {"scale", "spacing"})
      if (mesh_section->has(key)) {
        mesh_host = mesh_section;
        mesh_key = key;
        break;
      }
  }
  const std::vector<Suspect> suspects = {
      {"density", settings.material.density, 1e-2, 1e5, &params, "density"},
      params.has("dt")
          ? Suspect{"dt", settings.dt, 1e-9, 1e3, &params, "dt"}
          : Suspect{"dt (the pipeline's control period: this model has no dt)", settings.dt, 1e-9,
                    1e3, pipeline_dt.isNull() || pipeline_dt.isDefault() ? nullptr : &pipeline_dt,
                    nullptr},
      {"the mesh's element size", elementSize(mesh), 1e-7, 1e3, mesh_host, mesh_key},
      {"youngs_modulus", settings.material.youngs_modulus, 1e-3, 1e12, &params, "youngs_modulus"},
  };
  const Suspect* worst = nullptr;
  for (const Suspect& s : suspects)
    if (s.decadesOut() > 0.0 && (!worst || s.decadesOut() > worst->decadesOut())) worst = &s;

  std::string solver = failure.what();
  if (const auto at = solver.find("factorised: "); at != std::string::npos)
    solver = solver.substr(at + 12);
  std::ostringstream msg;
  msg << "this model's step matrix M/dt^2 + L cannot be factorised (" << solver << "): its inertia "
      << "min m_i/dt^2 = " << failure.min_inertia
      << " kg/s^2 against its stiffness max L_ii = " << failure.max_stiffness << " N/m";
  if (worst) {
    char decades[32];
    std::snprintf(decades, sizeof decades, "%.1f", worst->decadesOut());
    msg << "; " << worst->what << " = " << worst->value << " is " << decades
        << " orders of magnitude outside the physical range [" << worst->low << ", " << worst->high
        << "] (SI units)";
  } else {
    msg << "; every value is in its physical range (density, dt, element size, "
           "youngs_modulus), so the combination is to blame: fix nodes (`fixed`), or raise "
           "density or lower dt";
  }
  if (worst && worst->host && !worst->key) return worst->host->error(msg.str(), plugin);
  if (worst && worst->host) return worst->host->errorAt(worst->key, msg.str(), plugin);
  return params.error(msg.str(), plugin);
}

}  // namespace softafford::pd
