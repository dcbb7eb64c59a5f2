#include "pd_settings.hpp"

#include <string>
#include <vector>

#include "softafford/choice_table.hpp"
#include "softafford/material_parameters.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/model_step_parameters.hpp"

namespace softafford::pd {

namespace {

constexpr auto kForwardSolvers = choiceTable<ForwardSolver>(
    {{"local_global", ForwardSolver::LocalGlobal}, {"newton", ForwardSolver::Newton}});
constexpr auto kSensitivitySolvers = choiceTable<SensitivitySolver>(
    {{"krylov", SensitivitySolver::Krylov}, {"fixed_point", SensitivitySolver::FixedPoint}});
constexpr auto kPreconditioners =
    choiceTable<SensitivityPreconditioner>({{"pd_matrix", SensitivityPreconditioner::PdMatrix},
                                            {"hessian", SensitivityPreconditioner::Hessian}});

std::shared_ptr<const ParameterSchema> strainSchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->boolean("enabled").defaultValue(true).doc("corotational strain energy (ARAP projection)");
  s->real("stiffness")
      .unit("Pa")
      .optional()
      .greaterThan(0)
      .doc(
          "weight per rest measure, w = stiffness * V; default 2 * mu (matches linear elasticity's "
          "shear term near rest)");
  return s;
}

std::shared_ptr<const ParameterSchema> volumeSchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->boolean("enabled").defaultValue(true).doc(
      "volume (tets) / area (triangles) preservation: the product of F's singular values is "
      "projected into `range`");
  s->real("stiffness")
      .unit("Pa")
      .optional()
      .greaterThan(0)
      .doc(
          "weight per rest measure, w = stiffness * V; default k * lambda with k = 3 (tets) or 2 "
          "(triangles), which matches linear elasticity's bulk term near rest (DiffPD uses "
          "lambda, k times softer)");
  s->realVector("range", 2, 2)
      .defaultValue(std::vector<double>{1.0, 1.0})
      .min(0.0)
      .doc("[min, max] allowed product of singular values (det F)");
  return s;
}

std::shared_ptr<const ParameterSchema> bendingSchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->boolean("enabled").defaultValue(true).doc(
      "bending of triangle surfaces in 3D (ignored "
      "for planar meshes and tets)");
  s->real("stiffness")
      .unit("J")
      .defaultValue(0.5)
      .min(0.0)
      .doc(
          "per interior edge: energy stiffness/2 * 3/(A0 + A1) * |sum_k c_k x_k - p|^2 with the "
          "cot-weight stencil c (ShapeOp); 0.5 is the authors' SoftBend2D weight");
  return s;
}

/// The `step` and `static` sections; their defaults are stated here only (pdSchema()).
std::shared_ptr<const ParameterSchema> iterationSchema(ForwardSolver default_solver, int iterations,
                                                       double tolerance, const char* what) {
  auto s = std::make_shared<ParameterSchema>();
  s->choice("solver", kForwardSolvers, default_solver)
      .doc(std::string("forward solver of ") + what +
           ": PD local/global iterations, or Newton's method (each Newton system solved by CG; "
           "falls back to the local/global step where the Hessian is indefinite)");
  s->choice("preconditioner", kPreconditioners, SensitivityPreconditioner::Hessian)
      .doc(
          "newton only: what preconditions CG on each Newton system: the constant PD matrix, or "
          "a factor of the exact Hessian, kept across iterations and calls while it "
          "preconditions well (as jacobian.preconditioner: hessian; the PD matrix where the "
          "Hessian is not positive definite)");
  s->integer("iterations").defaultValue(iterations).min(1).max(100000).doc("maximum iterations");
  s->boolean("fixed_budget")
      .defaultValue(false)
      .doc(
          "`iterations` is a chosen budget (the authors' 10 PD iterations), not a limit: a solve "
          "that uses all of it before reaching the tolerance is counted as "
          "model_steps_at_fixed_budget in the run summary, not as unconverged");
  s->real("tolerance")
      .unit("m")
      .defaultValue(tolerance)
      .greaterThan(0)
      .doc("converged when no node moves more than this in one iteration");
  return s;
}

std::shared_ptr<const ParameterSchema> jacobianSchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->choice("solver", kSensitivitySolvers, SensitivitySolver::Krylov)
      .doc(
          "sensitivity solver: preconditioned CG (MINRES where the Hessian is indefinite) or the "
          "paper's fixed-point scheme (eq. 17); both use the prefactorised PD matrix");
  s->choice("preconditioner", kPreconditioners, SensitivityPreconditioner::PdMatrix)
      .doc(
          "krylov only: the constant PD matrix (factored once per contact set), or the exact "
          "Hessian (factored when needed and reused along a trajectory; falls back to pd_matrix "
          "where the Hessian is not positive definite)");
  s->real("tolerance")
      .defaultValue(1e-8)
      .greaterThan(0)
      .lessThan(1)
      .doc("relative residual ||b - H x|| / ||b||");
  s->integer("max_iterations").defaultValue(200).min(1).max(100000).doc("iteration limit");

  return s;
}

/// params[key], or (for a section not validated against pdSchema()) the defaults of the
/// sub-schema pdSchema() declares for it.
Value sectionOrDefaults(const Value& params, const std::string& key) {
  if (const Value* v = params.find(key); v && v->isMap()) return *v;
  Value empty = Value::map();
  std::vector<Diagnostic> diagnostics;
  pdSchema()->find(key)->subSchema()->validate(empty, "pd", diagnostics);
  if (!diagnostics.empty()) throw ConfigError(diagnostics);
  return empty;
}

IterationSettings readIterations(const Value& section) {
  IterationSettings s;
  s.solver = kForwardSolvers.read(section, "solver", "pd");
  s.max_iterations = static_cast<int>(section.getInt("iterations"));
  s.tolerance = section.getReal("tolerance");
  s.fixed_budget = section.getBool("fixed_budget");
  s.preconditioner = kPreconditioners.read(section, "preconditioner", "pd");
  // Written by the user (not a schema default) next to solver: local_global, which has no
  // linear solve to precondition.
  if (s.solver == ForwardSolver::LocalGlobal && section.written("preconditioner"))
    throw section.errorAt("preconditioner",
                          "preconditioner applies to solver: newton only (local_global solves "
                          "with the constant PD matrix)",
                          "pd");
  return s;
}

}  // namespace

std::shared_ptr<const ParameterSchema> pdSchema() {
  static const std::shared_ptr<const ParameterSchema> schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->section("mesh", meshSchema()).required().doc("the simulation mesh");
    s->nodeSet("fixed").optional().doc("nodes held at their rest positions");
    addMaterialParameters(*s);
    addTimeStepParameter(*s);
    addGravityParameter(*s);
    s->section("strain", strainSchema()).doc("corotational strain energy");
    s->section("volume", volumeSchema()).doc("volume / area preservation energy");
    s->section("bending", bendingSchema()).doc("bending energy (surfaces)");
    s->section("step", iterationSchema(ForwardSolver::LocalGlobal, 10, 1e-6, "step()"))
        .doc("implicit-Euler step solver (the authors: 10 local/global iterations)");
    s->section("static", iterationSchema(ForwardSolver::Newton, 100, 1e-10, "solveStatic()"))
        .doc("quasi-static equilibrium solver");
    s->section("jacobian", jacobianSchema()).doc("sensitivity (Jacobian, VJP) solver");
    s->integer("threads").defaultValue(1).min(1).max(256).doc(
        "threads for local projections, Hessian assembly and Jacobian columns");
    s->boolean("settle").defaultValue(false).doc(
        "start from the static equilibrium under `gravity` (fixed nodes at rest, contacts held "
        "at their rest positions, solved with `static` when the contacts are set) instead of "
        "the rest mesh; reset() returns to it. The strain reference stays the rest mesh");
    return s;
  }();
  return schema;
}

PdSettings parseSettings(const Value& params, const PluginContext& context, int dimension) {
  PdSettings s;
  MaterialSettings& m = s.material;
  static_cast<IsotropicMaterial&>(m) = readMaterialParameters(params);
  const Value strain = sectionOrDefaults(params, "strain");
  m.strain_enabled = strain.getBool("enabled");
  if (strain.has("stiffness")) m.strain_stiffness = strain.getReal("stiffness");
  const Value volume = sectionOrDefaults(params, "volume");
  m.volume_enabled = volume.getBool("enabled");
  if (volume.has("stiffness")) m.volume_stiffness = volume.getReal("stiffness");
  const Vector range = volume.getVector("range");
  m.volume_min = range(0);
  m.volume_max = range(1);
  if (m.volume_min > m.volume_max)
    throw volume.errorAt("range",
                         "min must not exceed max, got [" + std::to_string(range(0)) + ", " +
                             std::to_string(range(1)) + "]",
                         "pd");
  const Value bending = sectionOrDefaults(params, "bending");
  m.bending_enabled = bending.getBool("enabled");
  m.bending_stiffness = bending.getReal("stiffness");
  if (!m.strain_enabled && !m.volume_enabled && !(m.bending_enabled && dimension == 3))
    throw params.error("no energy enabled: enable strain, volume or bending", "pd");
  // The shared material bounds allow -1 < nu < 0; PD's volume energy weighs its projection by
  // k * lambda by default, and a negative weight is no projective constraint.
  if (m.volume_enabled && !m.volume_stiffness && m.poisson_ratio < 0.0)
    throw params.errorAt("poisson_ratio",
                         "nu < 0 makes Lame's lambda negative, and with it the default volume "
                         "stiffness k * lambda: give volume.stiffness, disable volume, or use "
                         "nu >= 0",
                         "pd");

  s.dt = readTimeStep(params, context, "pd");
  s.gravity = readGravity(params, dimension, "pd");
  s.step = readIterations(sectionOrDefaults(params, "step"));
  s.statics = readIterations(sectionOrDefaults(params, "static"));
  const Value jac = sectionOrDefaults(params, "jacobian");
  s.jacobian.solver = kSensitivitySolvers.read(jac, "solver", "pd");
  s.jacobian.preconditioner = kPreconditioners.read(jac, "preconditioner", "pd");
  if (s.jacobian.solver == SensitivitySolver::FixedPoint &&
      s.jacobian.preconditioner == SensitivityPreconditioner::Hessian) {
    throw jac.errorAt("preconditioner",
                      "preconditioner: hessian needs solver: krylov (the fixed-point scheme of "
                      "eq. 17 is defined on the constant PD matrix)",
                      "pd");
  }
  s.jacobian.tolerance = jac.getReal("tolerance");
  s.jacobian.max_iterations = static_cast<int>(jac.getInt("max_iterations"));

  s.threads = static_cast<int>(params.getInt("threads"));
  s.settle = params.getBool("settle");
  return s;
}

}  // namespace softafford::pd
