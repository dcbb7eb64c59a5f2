#include "mpc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "softafford/config_error.hpp"
#include "strain_rows.hpp"
#include "thread_cpu_clock.hpp"

namespace softafford::mpc {
namespace {

constexpr const char* kPlugin = "mpc";

RuntimeFault fault(const std::string& message) {
  return RuntimeFault("mpc: " + message);
}

std::string count(Index n) {
  return std::to_string(n);
}

}  // namespace

MpcController::MpcController(const Value& params, const PluginContext& context)
    : MpcController(mpcOptionsFrom(params)) {
  (void)context;
}

MpcController::MpcController(MpcControllerOptions options)
    : options_(std::move(options)), solver_(options_.settings) {}

std::vector<std::string> MpcController::metricNames() const {
  return {"solve_ms",           "evaluations", "constraints",      "active_constraints",
          "strain_rows_pruned", "budget_hit",  "infeasible_start", "model_max_strain"};
}

void MpcController::reset(int dimension, int contact_count, int marker_count) {
  (void)marker_count;
  for (std::size_t i = 0; i < options_.half_spaces.size(); ++i) {
    const HalfSpace& h = options_.half_spaces[i];
    const bool located = i < options_.half_space_entries.size();
    if (h.contact >= contact_count) {
      const std::string message = "contact " + std::to_string(h.contact) +
                                  " is not an index into the pipeline's " +
                                  std::to_string(contact_count) + " contacts (0-based)";
      if (located) throw options_.half_space_entries[i].errorAt("contact", message, kPlugin);
      throw fault(message);
    }
    if (h.normal.size() != dimension) {
      const std::string message = "expected d = " + std::to_string(dimension) + " numbers, got " +
                                  std::to_string(h.normal.size());
      if (located) throw options_.half_space_entries[i].errorAt("normal", message, kPlugin);
      throw fault(message);
    }
  }
  previous_plan_.resize(0);
  last_ = MpcResult{};
  metrics_.assign(metricNames().size(), std::numeric_limits<double>::quiet_NaN());
  status_.clear();
}

MpcProblem MpcController::buildProblem(const ControlInput& input) {
  ModelQuery* model = input.model;
  if (model == nullptr) throw fault("the pipeline gives no model (mpc needs one)");
  if (input.features == nullptr)
    throw fault("the pipeline gives no feature function (ControlInput::features)");
  const int d = input.dimension, l = input.contact_count;
  if (model->contactCount() != l)
    throw fault("the model drives " + std::to_string(model->contactCount()) +
                " contacts, the pipeline " + std::to_string(l));
  if (!(input.limits.max_action_norm > 0.0) || !std::isfinite(input.limits.max_action_norm))
    throw fault(
        "needs a per-step action bound: set limits.max_action_norm or limits.max_speed in the "
        "pipeline");

  const bool timed = record_stage_times_;
  double clock = timed ? threadCpuSeconds() : 0.0;
  const auto lap = [&clock, timed](double& stage) {
    if (!timed) return;
    const double now = threadCpuSeconds();
    stage = now - clock;
    clock = now;
  };
  const SolveReport report = model->jacobian(options_.jacobian, jacobian_);
  if (!report.converged && !report.fixed_budget)
    throw fault(std::string("the model's ") + jacobianModeName(options_.jacobian) +
                " Jacobian did not converge (" + report.method + ", " +
                std::to_string(report.iterations) + " iterations): " + report.message);
  if (jacobian_.rows() != d * model->nodeCount() || jacobian_.cols() != d * l ||
      !jacobian_.allFinite())
    throw fault("the model returned a Jacobian of " + count(jacobian_.rows()) + " x " +
                count(jacobian_.cols()) + " (expected " + count(d * model->nodeCount()) + " x " +
                count(d * l) + ", finite)");
  const SparseMatrix& phi = model->markerMatrix();
  if (phi.rows() != input.markers.size())
    throw fault("the model has " + count(phi.rows()) + " marker coordinates, the pipeline " +
                count(input.markers.size()));

  MpcProblem p;
  p.dimension = d;
  p.contact_count = l;
  p.horizon = options_.horizon;
  p.discount = options_.discount;
  p.max_action_norm = input.limits.max_action_norm;
  p.markers = input.markers;
  p.marker_jacobian = phi * jacobian_;
  lap(stage_times_.jacobian);
  p.kappa_target = input.kappa_target;
  p.weights = input.weights;
  p.half_spaces = options_.half_spaces;
  // The pipeline's per-contact action sets: their half-spaces, widened to contain an inward
  // ball (the admissible set is then convex; the safety filter projects onto the exact one).
  for (std::size_t j = 0; j < input.limits.action_sets.size(); ++j) {
    const ActionSet& set = input.limits.action_sets[j];
    for (std::size_t k = 0; k < set.halfspace_normals.size(); ++k) {
      const Vector& n = set.halfspace_normals[k];
      p.half_spaces.push_back(
          {static_cast<int>(j), n, std::max(set.offset(k), set.inward_radius * n.norm())});
    }
  }
  if (input.limits.strain) {
    const StrainLimit& limit = *input.limits.strain;
    LinearStrain strain;
    SparseMatrix gradient;
    model->strain(limit.measure, strain.current, &gradient);
    lap(stage_times_.strain);
    strain.jacobian = strainActionJacobian(gradient, jacobian_);
    lap(stage_times_.strain_jacobian);
    strain.min = limit.min + options_.strain_margin;
    strain.max = limit.max - options_.strain_margin;
    if (!(strain.min < strain.max))
      throw fault("strain_margin " + std::to_string(options_.strain_margin) +
                  " leaves no admissible strain within limits.strain_limit [" +
                  std::to_string(limit.min) + ", " + std::to_string(limit.max) + "]");
    p.strain = std::move(strain);
  }
  if (previous_plan_.size() == p.variableCount())
    p.initial_guess = shiftedWarmStart(previous_plan_, p.actionSize(), p.horizon);
  return p;
}

Vector MpcController::computeAction(const ControlInput& input) {
  if (metrics_.size() != metricNames().size())
    metrics_.assign(metricNames().size(), std::numeric_limits<double>::quiet_NaN());
  stage_times_ = MpcStageTimes{};
  const MpcProblem problem = buildProblem(input);
  const double solve_start = record_stage_times_ ? threadCpuSeconds() : 0.0;
  try {
    last_ = solver_.solve(problem, *input.features);
  } catch (const std::invalid_argument& e) {
    throw fault(std::string("inconsistent problem: ") + e.what());
  }
  if (record_stage_times_) stage_times_.solve = threadCpuSeconds() - solve_start;
  if (last_.first_action.size() != problem.actionSize() || !last_.first_action.allFinite())
    throw fault("the solver returned no finite action");
  previous_plan_ = last_.actions;

  const double model_max_strain = problem.strain ? problem.strain->current.maxCoeff()
                                                 : std::numeric_limits<double>::quiet_NaN();
  metrics_ = {1e3 * last_.solve_time_s,
              static_cast<double>(last_.evaluations),
              static_cast<double>(last_.constraint_count),
              static_cast<double>(last_.active_constraints),
              static_cast<double>(last_.strain_rows_pruned),
              last_.budget_hit ? 1.0 : 0.0,
              last_.infeasible_start ? 1.0 : 0.0,
              model_max_strain};
  char text[256];
  std::snprintf(text, sizeof(text),
                "%s, %d evals, %.2f ms, cost %.3e -> %.3e, %d/%d active, %d pruned, model "
                "strain %.4f%s%s",
                last_.status_name.c_str(), last_.evaluations, 1e3 * last_.solve_time_s,
                last_.initial_cost, last_.cost, last_.active_constraints, last_.constraint_count,
                last_.strain_rows_pruned, model_max_strain, last_.budget_hit ? ", budget hit" : "",
                last_.infeasible_start ? ", infeasible start" : "");
  status_ = text;
  return last_.first_action;
}

}  // namespace softafford::mpc
