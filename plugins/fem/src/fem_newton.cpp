// FemModel's nonlinear solves: Newton's method with a backtracking line search on the total
// potential, a linear predictor for the Dirichlet (contact) increment, and continuation
// (the action split into sub-increments) when a solve fails.
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "fem_model.hpp"
#include "softafford/config_error.hpp"
#include "softafford/interrupt.hpp"
#include "softafford/line_search.hpp"

namespace softafford::fem {

namespace {

Vector restrictTo(const Vector& full, const std::vector<int>& dofs) {
  Vector out(dofs.size());
  for (size_t r = 0; r < dofs.size(); ++r) out(r) = full(dofs[r]);
  return out;
}

void addTo(Vector& full, const std::vector<int>& dofs, const Vector& values, double scale) {
  for (size_t r = 0; r < dofs.size(); ++r) full(dofs[r]) += scale * values(r);
}

SolveReport failure(const std::string& message, int iterations, double residual) {
  SolveReport report;
  report.method = "newton";
  report.converged = false;
  report.iterations = iterations;
  report.residual = residual;
  report.message = message;
  return report;
}

}  // namespace

SolveReport FemModel::step(const Vector& action) {
  return solve(settings_.mode == StepMode::Dynamic, action);
}

SolveReport FemModel::solveStatic(const Vector& action) {
  return solve(false, action);
}

SolveReport FemModel::newton(Vector& q, const Vector* inertia_target, double force_scale) {
  const NewtonSettings& settings = settings_.newton;
  residual_history_.clear();
  const double scale = std::max(force_scale, std::numeric_limits<double>::min());
  // Residuals below this are round-off: the state cannot be represented more precisely.
  double inertia_stiffness = 0.0;
  if (inertia_target)
    inertia_stiffness =
        elastic_.nodalMass().norm() * std::sqrt(mesh_.dimension) / (settings_.dt * settings_.dt);
  const double roundoff_floor =
      elastic_.roundoffForce() + elastic_.positionRoundoff() * inertia_stiffness;
  Assembly assembly, probe;
  double best = std::numeric_limits<double>::infinity();
  int without_progress = 0;
  for (int iteration = 0;; ++iteration) {
    throwIfInterrupted("fem: Newton iteration");
    assemble(q, inertia_target, true, assembly);
    if (!assembly.elastic.admissible)
      return failure("fem: Newton reached an inadmissible state", iteration,
                     std::numeric_limits<double>::infinity());
    const Vector r = restrictTo(assembly.gradient, free_dofs_);
    const double norm = r.norm();
    const double roundoff = roundoff_floor + 1e-13 * assembly.force_magnitude;
    residual_history_.push_back(norm);
    if (norm <= settings.tolerance * scale || norm <= roundoff) {
      SolveReport report;
      report.method = "newton";
      report.iterations = iteration;
      report.residual = norm / scale;
      return report;
    }
    if (iteration >= settings.max_iterations) {
      std::ostringstream message;
      message << "fem: Newton did not converge in " << settings.max_iterations
              << " iterations (relative residual " << norm / scale << ", tolerance "
              << settings.tolerance << ")";
      return failure(message.str(), iteration, norm / scale);
    }
    // Stalled: no 10% improvement of the best residual for 8 iterations.
    if (norm < 0.9 * best) {
      best = norm;
      without_progress = 0;
    } else if (++without_progress >= 8) {
      std::ostringstream message;
      message << "fem: Newton stalled at relative residual " << norm / scale << " (tolerance "
              << settings.tolerance << ")";
      return failure(message.str(), iteration, norm / scale);
    }
    if (factorizeForDescent(assembly.hff) < 0.0)
      return failure(
          "fem: the tangent stiffness is singular (does the problem have enough fixed or "
          "contact nodes?)",
          iteration, norm / scale);
    const Vector direction = -cholesky_.solve(r);
    const double slope = r.dot(direction);
    const double noise = 1e-12 * assembly.potential_magnitude + elastic_.energyRoundoff();
    Vector trial;
    const LineSearchResult search = backtrackingLineSearch(
        assembly.potential, slope,
        [&](double alpha) -> std::optional<double> {
          trial = q;
          addTo(trial, free_dofs_, direction, alpha);
          bool admissible = false;
          const double value = potential(trial, inertia_target, admissible);
          if (!admissible) return std::nullopt;
          return value;
        },
        [&](double, double value) {
          if (!settings.line_search) return true;  // any admissible step
          if (!(value <= assembly.potential + noise)) return false;
          // The energy change is below its round-off: judge the step by the residual instead.
          assemble(trial, inertia_target, false, probe);
          return restrictTo(probe.gradient, free_dofs_).norm() < norm;
        });
    if (!search.accepted)
      return failure("fem: the line search found no decrease of the potential", iteration,
                     norm / scale);
    q = trial;
  }
}

SolveReport FemModel::increment(Vector& q, const Vector* inertia_target, const Vector& increment) {
  Assembly assembly;
  assemble(q, inertia_target, true, assembly);
  if (!assembly.elastic.admissible)
    return failure("fem: the starting state is inadmissible (element " +
                       std::to_string(assembly.elastic.bad_element) + " inverted)",
                   0, std::numeric_limits<double>::infinity());
  const int d = mesh_.dimension;
  const Vector r = restrictTo(assembly.gradient, free_dofs_);
  const Vector coupling = assembly.hfc * increment;
  const double force_scale =
      std::max(r.norm() + coupling.norm(), restrictTo(externalForce(), free_dofs_).norm());
  Vector guess = q;
  for (size_t j = 0; j < contacts_.size(); ++j)
    guess.segment(d * contacts_[j], d) += increment.segment(d * j, d);
  // Linear predictor: the Newton step of the linearised problem with the contacts moved.
  bool admissible = false;
  if (!free_dofs_.empty() && factorizeForDescent(assembly.hff) >= 0.0) {
    Vector predicted = guess;
    addTo(predicted, free_dofs_, cholesky_.solve(Vector(r + coupling)), -1.0);
    potential(predicted, inertia_target, admissible);
    if (admissible) guess = predicted;
  }
  if (!admissible) {
    potential(guess, inertia_target, admissible);
    if (!admissible)
      return failure("fem: moving the contacts inverts elements", 0,
                     std::numeric_limits<double>::infinity());
  }
  q = guess;
  SolveReport report = newton(q, inertia_target, force_scale);
  report.iterations += 1;  // the predictor is one linear solve
  return report;
}

SolveReport FemModel::solve(bool inertia, const Vector& action) {
  const int d = mesh_.dimension;
  if (action.size() != d * contactCount())
    throw RuntimeFault("fem: the action needs " + std::to_string(d * contactCount()) +
                       " entries (" + std::to_string(contactCount()) + " contacts x " +
                       std::to_string(d) + "), got " + std::to_string(action.size()));
  if (!action.allFinite()) throw RuntimeFault("fem: the action contains NaN or Inf");
  if (!inertia && settings_.fixed.empty() && contacts_.empty())
    return failure(
        "fem: quasi-static solve of a body without fixed or contact nodes: the stiffness is "
        "singular (rigid-body motions are free); the state is unchanged",
        0, std::numeric_limits<double>::infinity());
  const double h = settings_.dt;
  const Vector y = q_ + h * v_;
  Vector start = q_;
  for (int node : settings_.fixed) start.segment(d * node, d) = mesh_.rest.segment(d * node, d);

  SolveReport last;
  for (int pieces = 1; pieces <= 16; pieces *= 2) {
    Vector q = start;
    int iterations = 0;
    bool ok = true;
    for (int piece = 0; piece < pieces && ok; ++piece) {
      last = increment(q, inertia ? &y : nullptr, action / pieces);
      iterations += last.iterations;
      ok = last.converged;
    }
    last.iterations = iterations;
    // Splitting the action helps only when a solve failed far from a solution (inverted
    // elements, no descent); not when it stalled close to one.
    if (!ok && std::isfinite(last.residual) && last.residual < 1e-6) break;
    if (!ok) continue;
    v_ = inertia ? Vector((q - q_) / h) : Vector::Zero(q_.size());
    q_ = q;
    return last;
  }
  last.converged = false;
  last.message += "; the state is unchanged";
  return last;
}

}  // namespace softafford::fem
