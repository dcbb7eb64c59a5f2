// Parameters of the `pd` model plugin: the schema (with units and docs) and the parsed form.
#pragma once

#include <memory>
#include <optional>

#include "softafford/material_parameters.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/types.hpp"
#include "softafford/value.hpp"

namespace softafford::pd {

enum class ForwardSolver { LocalGlobal, Newton };
enum class SensitivitySolver { Krylov, FixedPoint };
/// Preconditioner of the Krylov sensitivity solves: the constant PD matrix A_ff (factored once
/// per contact set) or the exact Hessian H_ff, factored and reused while it preconditions well.
enum class SensitivityPreconditioner { PdMatrix, Hessian };

/// E, nu, density, thickness (triangle meshes, planar and surfaces) and mu(), lambda() from
/// the SDK's IsotropicMaterial; the energies' settings here.
struct MaterialSettings : IsotropicMaterial {
  bool strain_enabled = true;
  std::optional<double> strain_stiffness;  ///< Pa; default 2 mu
  bool volume_enabled = true;
  std::optional<double> volume_stiffness;  ///< Pa; default K lambda (K = 2 or 3 columns of F)
  double volume_min = 1.0, volume_max = 1.0;
  bool bending_enabled = true;
  double bending_stiffness = 0.5;  ///< J, surfaces only
};

struct IterationSettings {
  ForwardSolver solver = ForwardSolver::LocalGlobal;
  int max_iterations = 10;
  double tolerance = 1e-6;  ///< m, on the largest nodal change of one iteration
  /// Newton only: what preconditions the CG solve of each Newton system (the Hessian factor
  /// is the one the Jacobian of the same mode uses, kept across calls).
  SensitivityPreconditioner preconditioner = SensitivityPreconditioner::Hessian;
  /// `max_iterations` is a chosen budget (the authors' 10 PD iterations), not a limit: using
  /// all of it before the tolerance is reached is reported as SolveReport::fixed_budget.
  bool fixed_budget = false;
};

struct SensitivitySettings {
  SensitivitySolver solver = SensitivitySolver::Krylov;
  double tolerance = 1e-8;  ///< relative residual
  int max_iterations = 200;
  SensitivityPreconditioner preconditioner = SensitivityPreconditioner::PdMatrix;
};

struct PdSettings {
  MaterialSettings material;
  double dt = 0.01;  ///< s
  Vector gravity;    ///< m/s^2, size d (zero if not given)
  IterationSettings step;
  IterationSettings statics{ForwardSolver::Newton, 100, 1e-10, SensitivityPreconditioner::Hessian};
  SensitivitySettings jacobian;
  int threads = 1;
  /// Start from the static equilibrium under gravity (contacts held at rest), not the rest mesh.
  bool settle = false;
};

/// The plugin's schema (mesh: meshSchema(), fixed: NodeSet, material, solver settings).
std::shared_ptr<const ParameterSchema> pdSchema();

/// Reads validated parameters (defaults filled). `dimension` checks the gravity size.
/// Throws ConfigError for checks the schema cannot express.
PdSettings parseSettings(const Value& params, const PluginContext& context, int dimension);

}  // namespace softafford::pd
