#include "mpc_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <vector>

#include "horizon_cost.hpp"
#include "scaled_constraints.hpp"
#include "softafford/config_error.hpp"
#include "strain_rows.hpp"

namespace softafford::mpc {

namespace {

using Clock = std::chrono::steady_clock;

struct NloptHandle {
  explicit NloptHandle(nlopt_algorithm algorithm, unsigned n) : opt(nlopt_create(algorithm, n)) {
    if (opt == nullptr) throw RuntimeFault("mpc: NLopt could not create its optimiser");
  }
  ~NloptHandle() { nlopt_destroy(opt); }
  NloptHandle(const NloptHandle&) = delete;
  NloptHandle& operator=(const NloptHandle&) = delete;
  nlopt_opt opt;
};

void check(nlopt_result r, const char* what) {
  if (r < 0) throw RuntimeFault(std::string("mpc: NLopt rejected ") + what);
}

std::string resultName(nlopt_result r) {
  const char* name = nlopt_result_to_string(r);
  return name != nullptr ? name : "UNKNOWN";
}

// The main problem in scaled variables, with the best feasible iterate seen.
struct Scaled {
  Scaled(const MpcProblem& problem, const FeatureFunction& features, bool prune)
      : p(problem), cost(problem, features), constraints(problem, prune) {}
  const MpcProblem& p;
  HorizonCost cost;
  ScaledConstraints constraints;
  double a_max = 0.0, cost_scale = 1.0, feasible_tolerance = 1e-7;
  std::exception_ptr error;
  Vector best, last;  // best feasible iterate, last evaluated iterate
  double best_cost = std::numeric_limits<double>::infinity();
};

// The point anchor + tau (u - anchor) with the largest tau in [0, 1] that is feasible, by
// bisection: the anchor is feasible (the zero plan, or the recovery plan of an infeasible
// start) and every constraint convex, so the feasible part of the segment is [0, tau].
Vector scaledToward(const ScaledConstraints& constraints, const Vector& anchor, const Vector& u) {
  if (!u.allFinite()) return anchor;
  if (constraints.count() == 0 || constraints.maxViolation(u) <= 0.0) return u;
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (constraints.maxViolation(anchor + mid * (u - anchor)) <= 0.0 ? lo : hi) = mid;
  }
  return anchor + lo * (u - anchor);
}

double objective(unsigned n, const double* u_data, double* grad, void* data) {
  auto* s = static_cast<Scaled*>(data);
  const Eigen::Map<const Vector> u(u_data, n);
  const Vector x = s->a_max * u;
  Vector g;
  const double c = s->cost.evaluate(x, grad != nullptr ? &g : nullptr);
  if (grad != nullptr) Eigen::Map<Vector>(grad, n) = (s->cost_scale * s->a_max) * g;
  const double scaled = s->cost_scale * c;
  s->last = u;
  if (scaled < s->best_cost && s->constraints.maxViolation(u) <= s->feasible_tolerance) {
    s->best_cost = scaled;
    s->best = u;
  }
  return scaled;
}

// No exception may cross NLopt's C code: a fault (e.g. from the features) is kept and the
// solve forced to stop; solve() rethrows it.
double guardedObjective(unsigned n, const double* u, double* grad, void* data) {
  auto* s = static_cast<Scaled*>(data);
  try {
    return objective(n, u, grad, data);
  } catch (...) {
    if (!s->error) s->error = std::current_exception();
    return std::numeric_limits<double>::quiet_NaN();
  }
}

struct ForceStop {
  nlopt_opt opt;
  Scaled* s;
};

double stoppingObjective(unsigned n, const double* u, double* grad, void* data) {
  auto* f = static_cast<ForceStop*>(data);
  const double value = guardedObjective(n, u, grad, f->s);
  if (f->s->error) nlopt_force_stop(f->opt);
  return value;
}

void constraintsCallback(unsigned m, double* values, unsigned n, const double* u, double* grad,
                         void* data) {
  (void)m, (void)n;
  static_cast<Scaled*>(data)->constraints.evaluate(u, values, grad);
}

void configure(nlopt_opt opt, const MpcSettings& s) {
  check(nlopt_set_ftol_rel(opt, s.ftol_rel), "ftol_rel");
  check(nlopt_set_xtol_rel(opt, s.xtol_rel), "xtol_rel");
  check(nlopt_set_maxeval(opt, s.max_evaluations), "max_evaluations");
  if (s.max_time > 0.0) check(nlopt_set_maxtime(opt, s.max_time), "max_time");
}

// Infeasible start: minimise t over (u_0, t) with eps_e(a_0) - bound <= t for every element
// and bound side, and the norm and half-space bounds of step 0.
struct WorstViolation {
  const MpcProblem& p;
  Matrix rows;    // 2E x (d*l): +-a_max S_e
  Vector excess;  // 2E: eps_0 - eps_max, eps_min - eps_0
};

double worstObjective(unsigned n, const double* v, double* grad, void*) {
  if (grad != nullptr) {
    std::fill(grad, grad + n, 0.0);
    grad[n - 1] = 1.0;
  }
  return v[n - 1];
}

void worstConstraints(unsigned m, double* values, unsigned n, const double* v, double* grad,
                      void* data) {
  const auto* w = static_cast<const WorstViolation*>(data);
  const int d = w->p.dimension, n_a = w->p.actionSize();
  const Eigen::Map<const Vector> u(v, n_a);
  if (grad != nullptr) std::fill(grad, grad + static_cast<Index>(m) * n, 0.0);
  unsigned row = 0;
  for (int c = 0; c < w->p.contact_count; ++c, ++row) {
    values[row] = u.segment(static_cast<Index>(c) * d, d).squaredNorm() - 1.0;
    if (grad != nullptr)
      for (int k = 0; k < d; ++k) grad[row * n + c * d + k] = 2.0 * u(c * d + k);
  }
  for (const HalfSpace& h : w->p.half_spaces) {
    const double length = h.normal.norm();
    values[row] = h.normal.dot(u.segment(static_cast<Index>(h.contact) * d, d)) / length -
                  h.offset / (length * w->p.max_action_norm);
    if (grad != nullptr)
      for (int k = 0; k < d; ++k) grad[row * n + h.contact * d + k] = h.normal(k) / length;
    ++row;
  }
  const double t = v[n - 1];
  for (Index r = 0; r < w->rows.rows(); ++r, ++row) {
    values[row] = w->excess(r) + w->rows.row(r).dot(u) - t;
    if (grad != nullptr) {
      for (int k = 0; k < n_a; ++k) grad[row * n + k] = w->rows(r, k);
      grad[row * n + n - 1] = -1.0;
    }
  }
}

// Fills the prediction and bookkeeping of `result` from the plan x (m).
void finish(const MpcProblem& p, const FeatureFunction& features, const HorizonCost& cost,
            const ScaledConstraints& constraints, const MpcSettings& settings, const Vector& x,
            MpcResult& result) {
  const Index n_a = p.actionSize();
  result.actions = x;
  result.first_action = x.head(n_a);
  result.predicted_markers = p.markers + p.marker_jacobian * result.first_action;
  result.predicted_kappa = features.value(result.predicted_markers);
  result.cost = cost.evaluate(x, nullptr);
  result.initial_cost = cost.evaluate(Vector::Zero(x.size()), nullptr);
  const Vector u = x / p.max_action_norm;
  result.constraint_count = constraints.count();
  result.strain_rows_pruned = constraints.strainRowsPruned();
  result.active_constraints = constraints.activeCount(u, settings.active_tolerance);
  result.max_violation = result.constraint_count > 0 ? constraints.maxViolation(u) : 0.0;
  if (p.strain) {
    const LinearStrain& s = *p.strain;
    result.worst_violation_before = worstStrainViolation(s.current, s.min, s.max);
    result.worst_violation_after =
        worstStrainViolation(s.current + s.jacobian * result.first_action, s.min, s.max);
  }
}

MpcResult solveInfeasibleStart(const MpcProblem& p, const FeatureFunction& features,
                               const MpcSettings& settings) {
  const LinearStrain& s = *p.strain;
  const Index elements = s.current.size(), n_a = p.actionSize();
  WorstViolation w{p, Matrix(2 * elements, n_a), Vector(2 * elements)};
  w.rows.topRows(elements) = p.max_action_norm * s.jacobian;
  w.rows.bottomRows(elements) = -p.max_action_norm * s.jacobian;
  w.excess.head(elements) = s.current.array() - s.max;
  w.excess.tail(elements) = s.min - s.current.array();
  const unsigned n = static_cast<unsigned>(n_a + 1);
  const unsigned m = static_cast<unsigned>(p.contact_count + p.half_spaces.size() + 2 * elements);
  NloptHandle handle(NLOPT_LD_SLSQP, n);
  check(nlopt_set_min_objective(handle.opt, worstObjective, nullptr), "the objective");
  const std::vector<double> tolerances(m, settings.constraint_tolerance);
  check(nlopt_add_inequality_mconstraint(handle.opt, m, worstConstraints, &w, tolerances.data()),
        "the constraints");
  configure(handle.opt, settings);
  std::vector<double> v(n, 0.0);
  v[n - 1] = w.excess.maxCoeff();
  double value = 0.0;
  MpcResult result;
  result.status = nlopt_optimize(handle.opt, v.data(), &value);
  result.evaluations = nlopt_get_numevals(handle.opt);
  Vector u = Eigen::Map<const Vector>(v.data(), n_a);
  // The norm bound may be met only to the solver's tolerance: project onto it.
  for (int c = 0; c < p.contact_count; ++c) {
    auto block = u.segment(static_cast<Index>(c) * p.dimension, p.dimension);
    if (block.norm() > 1.0) block /= block.norm();
  }
  if (!u.allFinite()) u.setZero();
  Vector x = Vector::Zero(p.variableCount());
  x.head(n_a) = p.max_action_norm * u;
  // Keep the worst violation from growing: the solver's point, or no motion.
  if (worstStrainViolation(s.current + s.jacobian * x.head(n_a), s.min, s.max) >
      worstStrainViolation(s.current, s.min, s.max))
    x.setZero();
  HorizonCost cost(p, features);
  ScaledConstraints constraints(p, settings.prune_strain);
  finish(p, features, cost, constraints, settings, x, result);
  result.infeasible_start = true;
  result.status_name = "INFEASIBLE_START (" + resultName(result.status) + ")";
  result.budget_hit =
      result.status == NLOPT_MAXTIME_REACHED || result.status == NLOPT_MAXEVAL_REACHED;
  return result;
}

}  // namespace

namespace {

// The cost problem from a feasible anchor plan u_anchor (scaled, h*d*l): the zero plan
// normally, the recovery plan of an infeasible start (see solve()).
MpcResult solveFrom(const MpcProblem& p, const FeatureFunction& features,
                    const MpcSettings& settings_, const Vector& anchor) {
  const Index n = p.variableCount();
  Scaled s(p, features, settings_.prune_strain);
  s.a_max = p.max_action_norm;
  s.feasible_tolerance = std::max(1e-7, 10.0 * settings_.constraint_tolerance);
  const double curvature = s.cost.curvatureScale();
  if (std::isfinite(curvature) && curvature > 0.0) {
    s.cost_scale = 1.0 / (s.a_max * s.a_max * curvature);
  } else {
    const double c0 = s.cost.evaluate(Vector::Zero(n), nullptr);
    s.cost_scale = c0 > 0.0 ? 1.0 / c0 : 1.0;
  }

  Vector u0 = p.initial_guess.size() == n ? Vector(p.initial_guess / s.a_max) : anchor;
  for (Index i = 0; i < p.horizon * p.contact_count; ++i) {
    auto block = u0.segment(i * p.dimension, p.dimension);
    if (block.norm() > 1.0) block /= block.norm();
  }
  // A warm start that breaks a linear bound is still a valid start for SLSQP; the anchor is
  // feasible (the zero plan: half-space offsets >= 0) and seeds the best iterate.
  s.best = anchor;
  s.best_cost = s.cost_scale * s.cost.evaluate(s.a_max * anchor, nullptr);

  NloptHandle handle(settings_.algorithm, static_cast<unsigned>(n));
  ForceStop stop{handle.opt, &s};
  check(nlopt_set_min_objective(handle.opt, stoppingObjective, &stop), "the objective");
  const unsigned m = static_cast<unsigned>(s.constraints.count());
  if (m > 0) {
    const std::vector<double> tolerances(m, settings_.constraint_tolerance);
    check(
        nlopt_add_inequality_mconstraint(handle.opt, m, constraintsCallback, &s, tolerances.data()),
        "the constraints (is the algorithm able to take inequality constraints?)");
  }
  configure(handle.opt, settings_);
  std::vector<double> u(u0.data(), u0.data() + n);
  double value = 0.0;
  MpcResult result;
  result.status = nlopt_optimize(handle.opt, u.data(), &value);
  if (s.error) std::rethrow_exception(s.error);
  result.evaluations = nlopt_get_numevals(handle.opt);
  result.status_name = resultName(result.status);
  result.budget_hit =
      result.status == NLOPT_MAXTIME_REACHED || result.status == NLOPT_MAXEVAL_REACHED;

  // Candidates: the solver's point if feasible, the best feasible iterate seen (the zero plan
  // at worst), and the solver's and the last evaluated points scaled toward 0 until feasible
  // (they differ when a budget stopped the solver): the cheapest feasible one is returned.
  Vector plan = Eigen::Map<const Vector>(u.data(), n);
  const auto scaledCost = [&](const Vector& v) {
    return s.cost_scale * s.cost.evaluate(s.a_max * v, nullptr);
  };
  const bool returned_feasible =
      plan.allFinite() && (m == 0 || s.constraints.maxViolation(plan) <= s.feasible_tolerance);
  double plan_cost = returned_feasible ? scaledCost(plan) : std::numeric_limits<double>::infinity();
  if (s.best_cost < plan_cost) {
    plan = s.best;
    plan_cost = s.best_cost;
    result.used_best_feasible = true;
  }
  if (!returned_feasible || result.budget_hit) {
    const Vector returned = Eigen::Map<const Vector>(u.data(), n);
    const Vector last = s.last;
    for (const Vector* source : {&last, &returned}) {
      if (source->size() != n) continue;
      const Vector scaled = scaledToward(s.constraints, anchor, *source);
      const double c = scaledCost(scaled);
      if (c < plan_cost) {
        plan = scaled;
        plan_cost = c;
        result.scaled_down = true;
        result.used_best_feasible = false;
      }
    }
  }
  // SLSQP meets the norm bounds to its tolerance: put every block on the ball exactly (a
  // relative change below 1e-7, so the other constraints move by as little).
  for (Index i = 0; i < p.horizon * p.contact_count; ++i) {
    auto block = plan.segment(i * p.dimension, p.dimension);
    if (block.norm() > 1.0) block /= block.norm();
  }
  finish(p, features, s.cost, s.constraints, settings_, s.a_max * plan, result);
  return result;
}

}  // namespace

MpcResult MpcSolver::solve(const MpcProblem& p, const FeatureFunction& features) const {
  validate(p, features.size());
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  if (!p.strain || worstStrainViolation(p.strain->current, p.strain->min, p.strain->max) <= 0.0) {
    MpcResult result = solveFrom(p, features, settings_, Vector::Zero(p.variableCount()));
    result.solve_time_s = elapsed();
    return result;
  }
  MpcResult recovery = solveInfeasibleStart(p, features, settings_);
  const double before = recovery.worst_violation_before, after = recovery.worst_violation_after;
  if (!settings_.recover_with_cost || !(after < before)) {
    recovery.solve_time_s = elapsed();
    return recovery;
  }
  // The task goes on while the violation shrinks: minimise the cost with every strain bound
  // relaxed by r = (v_0 + max(v*, 0)) / 2 (v_0 the worst violation now, v* the least one
  // action can reach), so the worst predicted violation is at most halfway from v_0 to v*.
  // The recovery plan (a_0 reaching v*, then standing still) is feasible for it: the anchor.
  MpcProblem relaxed = p;
  const double r = 0.5 * (before + std::max(after, 0.0));
  relaxed.strain->max += r;
  relaxed.strain->min -= r;
  relaxed.initial_guess.resize(0);
  const Vector anchor = recovery.actions / p.max_action_norm;
  MpcResult result = solveFrom(relaxed, features, settings_, anchor);
  result.evaluations += recovery.evaluations;
  const LinearStrain& s = *p.strain;
  result.worst_violation_before = before;
  result.worst_violation_after =
      worstStrainViolation(s.current + s.jacobian * result.first_action, s.min, s.max);
  result.infeasible_start = true;
  result.status_name = "INFEASIBLE_START, COST (" + result.status_name + ")";
  result.solve_time_s = elapsed();
  return result;
}

}  // namespace softafford::mpc
