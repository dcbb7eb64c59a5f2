#include "pd_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "krylov.hpp"
#include "message_format.hpp"
#include "softafford/config_error.hpp"
#include "softafford/contact_nodes.hpp"
#include "softafford/interrupt.hpp"
#include "softafford/line_search.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/node_selection.hpp"
#include "step_matrix_diagnosis.hpp"

namespace softafford::pd {

namespace {

Mesh meshFromParams(const Value& params) {
  return buildMesh(params.at("mesh"));
}

NodeList fixedFromParams(const Value& params, const Mesh& mesh) {
  if (!params.has("fixed")) return {};
  return resolveNodeSet(mesh, params.at("fixed"));
}
}  // namespace

PdModel::PdModel(const Value& params, const PluginContext& context)
    : name_(context.plugin_name.empty() ? "pd" : context.plugin_name),
      mesh_(meshFromParams(params)),
      fixed_(fixedFromParams(params, mesh_)),
      settings_(parseSettings(params, context, mesh_.dimension)) {
  try {
    initialise();
  } catch (const MeshError& e) {
    throw params.errorAt("mesh", e.what(), name_);
  } catch (const StepMatrixError& e) {
    throw stepMatrixConfigError(params, context.dt_entry, mesh_, settings_, e, name_);
  }
}

PdModel::PdModel(Mesh mesh, NodeList fixed, PdSettings settings, std::string name)
    : name_(std::move(name)),
      mesh_(std::move(mesh)),
      fixed_(std::move(fixed)),
      settings_(std::move(settings)) {
  initialise();
}

void PdModel::initialise() {
  const int d = mesh_.dimension;
  if (settings_.gravity.size() != d) settings_.gravity = Vector::Zero(d);
  std::sort(fixed_.begin(), fixed_.end());
  fixed_.erase(std::unique(fixed_.begin(), fixed_.end()), fixed_.end());
  for (int f : fixed_)
    if (f < 0 || f >= mesh_.nodeCount())
      throw MeshError("pd: fixed node " + std::to_string(f) + " is out of range (mesh has " +
                      std::to_string(mesh_.nodeCount()) + " nodes)");
  built_ = buildMeshConstraints(mesh_, settings_.material);
  system_ =
      std::make_unique<PdSystem>(d, mesh_.nodeCount(), std::move(built_.groups), built_.node_mass,
                                 settings_.dt, settings_.gravity, settings_.threads);
  built_.groups.clear();
  system_->setBoundary(fixed_, contacts_);
  for (int t = 0; t < settings_.threads; ++t)
    workspaces_.push_back(std::make_unique<CholmodFactor::Workspace>());
  reset();
}

void PdModel::setContacts(const NodeList& nodes) {
  if (const auto problem = findContactNodeProblem(nodes, mesh_.nodeCount(), fixed_))
    throw ConfigError(Diagnostic{{}, "contacts", name_, problem->message()});
  system_->setBoundary(fixed_, nodes);
  contacts_ = nodes;
  clearWarmStart();
  for (HessianPreconditioner& h : hessian_preconditioner_) h.clear();  // new pattern of H_ff
  if (settings_.settle) settle();
}

void PdModel::reset() {
  q_ = initialPositions();
  v_ = Vector::Zero(q_.size());
  trace_.clear();
}

void PdModel::setState(const Vector& q, const Vector& v) {
  if (q.size() != q_.size() || v.size() != v_.size())
    throw RuntimeFault("pd: setState expects vectors of size " + std::to_string(q_.size()) +
                       ", got " + std::to_string(q.size()) + " and " + std::to_string(v.size()));
  if (!q.allFinite() || !v.allFinite()) throw RuntimeFault("pd: setState given NaN or Inf");
  q_ = q;
  v_ = v;
}

Eigen::MatrixXd PdModel::stateMatrix(const Vector& q) const {
  const int d = mesh_.dimension, n = mesh_.nodeCount();
  Eigen::MatrixXd X(n, d);
  for (int i = 0; i < n; ++i) X.row(i) = q.segment(d * i, d).transpose();
  return X;
}

Vector PdModel::stateVector(const Eigen::MatrixXd& X) const {
  const int d = mesh_.dimension;
  Vector q(X.size());
  for (Index i = 0; i < X.rows(); ++i) q.segment(d * i, d) = X.row(i).transpose();
  return q;
}

void PdModel::checkAction(const Vector& action, const char* what) const {
  const Index expected = static_cast<Index>(mesh_.dimension) * contactCount();
  if (action.size() != expected)
    throw RuntimeFault(std::string("pd: ") + what + " expects an action of size d*l = " +
                       std::to_string(expected) + ", got " + std::to_string(action.size()));
  if (!action.allFinite()) throw RuntimeFault(std::string("pd: ") + what + " given NaN/Inf");
}

void PdModel::prescribe(Eigen::MatrixXd& X, const Eigen::MatrixXd& current,
                        const Vector& action) const {
  const int d = mesh_.dimension;
  for (int f : fixed_) X.row(f) = mesh_.rest.segment(d * f, d).transpose();
  for (size_t j = 0; j < contacts_.size(); ++j)
    X.row(contacts_[j]) = current.row(contacts_[j]) + action.segment(d * j, d).transpose();
}

SolveReport PdModel::step(const Vector& action) {
  checkAction(action, "step");
  const double dt = settings_.dt;
  const Eigen::MatrixXd Xq = stateMatrix(q_), V = stateMatrix(v_);
  Eigen::MatrixXd Y = Xq + dt * V;
  Y.rowwise() += (dt * dt) * settings_.gravity.transpose();
  Eigen::MatrixXd X = Y;
  prescribe(X, Xq, action);
  SolveReport report = solveForward(SystemMode::Step, &Y, X, settings_.step);
  Eigen::MatrixXd Vnew = (X - Xq) / dt;
  for (int f : fixed_) Vnew.row(f).setZero();
  q_ = stateVector(X);
  v_ = stateVector(Vnew);
  return report;
}

SolveReport PdModel::solveStatic(const Vector& action) {
  checkAction(action, "solveStatic");
  const Eigen::MatrixXd Xq = stateMatrix(q_);
  Eigen::MatrixXd X = Xq;
  prescribe(X, Xq, action);
  system_->factor(SystemMode::Static);  // throws if the static problem is undetermined
  SolveReport report = solveForward(SystemMode::Static, nullptr, X, settings_.statics);
  q_ = stateVector(X);
  v_.setZero();
  return report;
}

SolveReport PdModel::solveForward(SystemMode mode, const Eigen::MatrixXd* Y, Eigen::MatrixXd& X,
                                  const IterationSettings& it) {
  SolveReport report =
      it.solver == ForwardSolver::Newton ? newton(mode, Y, X, it) : localGlobal(mode, Y, X, it);
  if (!X.allFinite())
    throw RuntimeFault("pd: the " + report.method + " solve produced NaN/Inf positions");
  return report;
}

namespace {
double maxFreeChange(const PdSystem& system, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  double change = 0.0;
  for (int node : system.freeNodes())
    change = std::max(change, (A.row(node) - B.row(node)).cwiseAbs().maxCoeff());
  return change;
}
}  // namespace

SolveReport PdModel::localGlobal(SystemMode mode, const Eigen::MatrixXd* Y, Eigen::MatrixXd& X,
                                 const IterationSettings& it) {
  SolveReport report;
  report.method = "pd-local-global";
  trace_.clear();
  Eigen::MatrixXd P;
  trace_.push_back(system_->objective(mode, X, Y, &P));
  report.converged = false;
  for (int k = 1; k <= it.max_iterations; ++k) {
    throwIfInterrupted("pd: local/global iteration");
    const Eigen::MatrixXd rhs = system_->globalRhs(mode, X, Y, P);
    const Eigen::MatrixXd previous = X;
    system_->globalSolve(mode, rhs, X);
    const double change = maxFreeChange(*system_, X, previous);
    report.iterations = k;
    report.residual = change;
    const bool last = change <= it.tolerance || k == it.max_iterations;
    // The projections at X feed the next local step; after the last one they are only
    // needed for the objective trace.
    if (!last || record_trace_) trace_.push_back(system_->objective(mode, X, Y, &P));
    if (change <= it.tolerance) {
      report.converged = true;
      break;
    }
  }
  if (system_->freeCount() == 0) report.converged = true;
  report.tolerance = it.tolerance;
  report.fixed_budget = !report.converged && it.fixed_budget;
  if (!report.converged)
    report.message = "pd: local/global stopped after " + std::to_string(report.iterations) +
                     " iterations with a nodal change of " + shortNumber(report.residual) +
                     " m > tolerance " + shortNumber(it.tolerance) + " m" +
                     (report.fixed_budget ? " (the configured fixed budget)" : "");
  return report;
}

SolveReport PdModel::newton(SystemMode mode, const Eigen::MatrixXd* Y, Eigen::MatrixXd& X,
                            const IterationSettings& it) {
  SolveReport report;
  report.method = "newton";
  trace_.clear();
  Eigen::MatrixXd P;
  double g = system_->objective(mode, X, Y, &P);
  trace_.push_back(g);
  report.converged = system_->freeCount() == 0;
  double grad0 = -1.0;
  int fallbacks = 0;
  SensitivitySettings inner;
  inner.tolerance = 1e-2;
  inner.max_iterations = 400;
  inner.preconditioner = it.preconditioner;
  for (int k = 1; k <= it.max_iterations && !report.converged; ++k) {
    throwIfInterrupted("pd: Newton iteration");
    const Vector grad = system_->gradient(mode, X, Y, P);
    const double gnorm = grad.norm();
    if (grad0 < 0.0) grad0 = std::max(gnorm, 1e-300);
    system_->assembleHessian(mode, X);
    inner.tolerance = std::clamp(gnorm / grad0, 1e-12, 1e-2);
    Eigen::MatrixXd delta = Eigen::MatrixXd::Zero(grad.size(), 1);
    const Eigen::MatrixXd rhs = -grad;
    bool negative_curvature = false;
    solveSensitivity(mode, rhs, delta, inner, /*allow_minres=*/false, &negative_curvature);
    double slope = grad.dot(delta.col(0));
    if (negative_curvature || !delta.allFinite() || !(slope < 0.0)) {
      // Indefinite Hessian: take the PD (local/global) step, a descent direction.
      system_->applyPreconditioner(mode, rhs, delta, workspaces_[0].get());
      slope = grad.dot(delta.col(0));
      ++fallbacks;
    }
    const Vector step = delta.col(0);
    const double step_max = step.cwiseAbs().maxCoeff();
    Eigen::MatrixXd X_trial, P_trial;
    const LineSearchResult search = backtrackingLineSearch(
        g, slope,
        [&](double alpha) -> std::optional<double> {
          X_trial = X;
          system_->addToFree(step, alpha, X_trial);
          return system_->objective(mode, X_trial, Y, &P_trial);
        },
        [&](double alpha, double g_trial) {
          // Near the solution the objective's change drops below round-off; the full step is
          // then accepted if it reduces the gradient.
          if (alpha != 1.0) return false;
          const double g_after = system_->gradient(mode, X_trial, Y, P_trial).norm();
          return g_after < gnorm && std::abs(g_trial - g) <= 1e-10 * std::abs(g);
        });
    const bool accepted = search.accepted;
    const double g_trial = search.value;
    if (!accepted && step_max <= it.tolerance) {
      report.converged = true;  // nothing left to gain: the step is below the tolerance
      report.iterations = k;
      report.residual = step_max;
      break;
    }
    if (!accepted) {
      report.residual = step_max;
      report.message = "pd: Newton line search failed after " + std::to_string(k) +
                       " iterations (step " + shortNumber(step_max) + " m)";
      break;
    }
    X = X_trial;
    P = P_trial;
    g = g_trial;
    trace_.push_back(g);
    report.iterations = k;
    report.residual = step_max;
    // Converged when the proposed full step is below the tolerance.
    if (step_max <= it.tolerance) report.converged = true;
  }
  if (fallbacks > 0) report.method = "newton+pd-steps";
  report.tolerance = it.tolerance;
  // Only running out of iterations uses the budget; a failed line search is a failure.
  report.fixed_budget = !report.converged && it.fixed_budget && report.message.empty();
  if (!report.converged && report.message.empty())
    report.message = "pd: Newton stopped after " + std::to_string(report.iterations) +
                     " iterations with a nodal change of " + shortNumber(report.residual) +
                     " m > tolerance " + shortNumber(it.tolerance) + " m" +
                     (report.fixed_budget ? " (the configured fixed budget)" : "");
  return report;
}

std::string PdModel::convergeForwardSolves(double tolerance) {
  for (IterationSettings* it : {&settings_.step, &settings_.statics}) {
    it->solver = ForwardSolver::Newton;
    it->preconditioner = SensitivityPreconditioner::Hessian;
    it->max_iterations = std::max(it->max_iterations, 200);
    it->tolerance = tolerance;
    it->fixed_budget = false;
  }
  return "newton (CG preconditioned by the Hessian factor), tolerance " + shortNumber(tolerance) +
         " m on the largest nodal step, at most " + std::to_string(settings_.step.max_iterations) +
         " iterations";
}

double PdModel::elasticEnergy() {
  return system_->project(stateMatrix(q_), nullptr);
}

Vector PdModel::elasticForces() {
  const Eigen::MatrixXd X = stateMatrix(q_);
  Eigen::MatrixXd P;
  system_->project(X, &P);
  return -stateVector(system_->elasticGradient(X, P));
}

}  // namespace softafford::pd
