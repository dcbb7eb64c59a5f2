#include "pd_settings.hpp"

#include <string>
#include <vector>

#include "softafford/mesh_io.hpp"

namespace softafford::pd {

namespace {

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

std::shared_ptr<const ParameterSchema> iterationSchema(const char* default_solver, int iterations,
                                                       double tolerance, const char* what) {
  auto s = std::make_shared<ParameterSchema>();
  s->choice("solver", {"local_global", "newton"})
      .defaultValue(default_solver)
      .doc(std::string("forward solver of ") + what +
           ": PD local/global iterations, or Newton's method (each Newton system solved by CG; "
           "falls back to the local/global step where the Hessian is indefinite)");
  s->choice("preconditioner", {"pd_matrix", "hessian"})
      .defaultValue("hessian")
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
  s->choice("solver", {"krylov", "fixed_point"})
      .defaultValue("krylov")
      .doc(
          "sensitivity solver: preconditioned CG (MINRES where the Hessian is indefinite) or the "
          "paper's fixed-point scheme (eq. 17); both use the prefactorised PD matrix");
  s->choice("preconditioner", {"pd_matrix", "hessian"})
      .defaultValue("pd_matrix")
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

Value sectionOrDefaults(const Value& params, const std::string& key,
                        const std::shared_ptr<const ParameterSchema>& schema) {
  if (const Value* v = params.find(key); v && v->isMap()) return *v;
  Value empty = Value::map();
  std::vector<Diagnostic> diagnostics;
  schema->validate(empty, "pd", diagnostics);
  if (!diagnostics.empty()) throw ConfigError(diagnostics);
  return empty;
}

IterationSettings readIterations(const Value& section) {
  IterationSettings s;
  s.solver =
      section.getString("solver") == "newton" ? ForwardSolver::Newton : ForwardSolver::LocalGlobal;
  s.max_iterations = static_cast<int>(section.getInt("iterations"));
  s.tolerance = section.getReal("tolerance");
  s.fixed_budget = section.getBool("fixed_budget");
  s.preconditioner = section.getString("preconditioner") == "hessian"
                         ? SensitivityPreconditioner::Hessian
                         : SensitivityPreconditioner::PdMatrix;
  // Written in the file (not a schema default) next to solver: local_global, which has no
  // linear solve to precondition.
  if (s.solver == ForwardSolver::LocalGlobal && section.at("preconditioner").location().line > 0)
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
    s->real("youngs_modulus").unit("Pa").defaultValue(1e4).greaterThan(0).doc("Young's modulus E");
    s->real("poisson_ratio")
        .defaultValue(0.4)
        .min(0.0)
        .lessThan(0.5)
        .doc("Poisson's ratio nu (Lame parameters of 3D / plane strain)");
    s->real("density").unit("kg/m^3").defaultValue(1000.0).greaterThan(0).doc(
        "mass density; lumped masses density * measure / nodes per element (times thickness "
        "for triangles)");
    s->real("thickness")
        .unit("m")
        .defaultValue(1.0)
        .greaterThan(0)
        .doc(
            "thickness of triangle meshes (planar and surfaces): scales masses and energy weights "
            "(1 m reproduces the authors' 2D set-up)");
    s->real("dt").unit("s").optional().greaterThan(0).doc(
        "time step of step(); default: the pipeline's dt");
    s->realVector("gravity", 2, 3)
        .unit("m/s^2")
        .optional()
        .doc("gravity acceleration, size d; default zero");
    s->section("strain", strainSchema()).doc("corotational strain energy");
    s->section("volume", volumeSchema()).doc("volume / area preservation energy");
    s->section("bending", bendingSchema()).doc("bending energy (surfaces)");
    s->section("step", iterationSchema("local_global", 10, 1e-6, "step()"))
        .doc("implicit-Euler step solver (the authors: 10 local/global iterations)");
    s->section("static", iterationSchema("newton", 100, 1e-10, "solveStatic()"))
        .doc("quasi-static equilibrium solver");
    s->section("jacobian", jacobianSchema()).doc("sensitivity (Jacobian, VJP) solver");
    s->integer("threads").defaultValue(1).min(1).max(256).doc(
        "threads for local projections, Hessian assembly and Jacobian columns");
    return s;
  }();
  return schema;
}

PdSettings parseSettings(const Value& params, const PluginContext& context, int dimension) {
  PdSettings s;
  MaterialSettings& m = s.material;
  m.youngs_modulus = params.getReal("youngs_modulus");
  m.poisson_ratio = params.getReal("poisson_ratio");
  m.density = params.getReal("density");
  m.thickness = params.getReal("thickness");
  const Value strain = sectionOrDefaults(params, "strain", strainSchema());
  m.strain_enabled = strain.getBool("enabled");
  if (strain.has("stiffness")) m.strain_stiffness = strain.getReal("stiffness");
  const Value volume = sectionOrDefaults(params, "volume", volumeSchema());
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
  const Value bending = sectionOrDefaults(params, "bending", bendingSchema());
  m.bending_enabled = bending.getBool("enabled");
  m.bending_stiffness = bending.getReal("stiffness");
  if (!m.strain_enabled && !m.volume_enabled && !(m.bending_enabled && dimension == 3))
    throw params.error("no energy enabled: enable strain, volume or bending", "pd");

  s.dt = params.has("dt") ? params.getReal("dt") : context.dt;
  if (!(s.dt > 0.0))
    throw params.error("dt must be > 0 (the pipeline's dt is used by default)", "pd");
  s.gravity = Vector::Zero(dimension);
  if (params.has("gravity")) {
    const Vector g = params.getVector("gravity");
    if (g.size() != dimension)
      throw params.errorAt("gravity",
                           "expected " + std::to_string(dimension) +
                               " components (the mesh's dimension), got " +
                               std::to_string(g.size()),
                           "pd");
    s.gravity = g;
  }
  s.step = readIterations(
      sectionOrDefaults(params, "step", iterationSchema("local_global", 10, 1e-6, "step()")));
  s.statics = readIterations(
      sectionOrDefaults(params, "static", iterationSchema("newton", 100, 1e-10, "solveStatic()")));
  const Value jac = sectionOrDefaults(params, "jacobian", jacobianSchema());
  s.jacobian.solver = jac.getString("solver") == "fixed_point" ? SensitivitySolver::FixedPoint
                                                               : SensitivitySolver::Krylov;
  s.jacobian.preconditioner = jac.getString("preconditioner") == "hessian"
                                  ? SensitivityPreconditioner::Hessian
                                  : SensitivityPreconditioner::PdMatrix;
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
  return s;
}

}  // namespace softafford::pd
