// The `mpc` controller (paper Sec. III-D, eqs. 6-8): each step it linearises the pipeline's
// model at its current state and solves the horizon problem of mpc_problem.hpp with NLopt.
//
// Per step, with d dimension, l contacts, e markers, o features, E elements:
// - M = Phi J ((d*e) x (d*l)), J = dq/da of the model (parameter `jacobian`, default static).
// - Prediction from the MEASURED markers ControlInput::markers (visual feedback, Sec.
//   III-D3): s_{k+1} = s_k + M a_k; the features at every predicted s_k through
//   ControlInput::features (the pipeline's feature stack).
// - a_max = ControlInput::limits.max_action_norm (m per contact per step; required > 0).
// - Strain, when the pipeline's `limits:` has a strain_limit: eps_0 and G = d eps/dq from the
//   MODEL (ModelQuery::strain with the limit's measure), S = G J. The strain is measured on
//   the model, which the core steps with every applied action: it mirrors the commanded
//   motion, not the measured markers (the plant's own strain is not observable; the world's
//   true strain is what the run logs as max_strain).
// - Half-spaces from the parameters; warm start from the previous plan shifted by one step.
// The applied action is the plan's first action. predictedFeatures() = kappa(s_1).
// Faults (RuntimeFault, naming the cause): no model, no features, no action bound, sizes that
// disagree, a Jacobian that did not converge, a problem the solver rejects.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mpc_parameters.hpp"
#include "mpc_solver.hpp"
#include "softafford/controller.hpp"
#include "softafford/plugin_context.hpp"

namespace softafford::mpc {

/// CPU time (s, of the calling thread) of the stages of the last computeAction().
struct MpcStageTimes {
  double jacobian = 0.0;         ///< the model's deformation Jacobian J (and M = Phi J)
  double strain = 0.0;           ///< eps_0 and G = d eps / dq from the model
  double strain_jacobian = 0.0;  ///< S = G J
  double solve = 0.0;            ///< MpcSolver::solve (rows, NLopt, prediction)
};

class MpcController : public Controller {
 public:
  MpcController(const Value& params, const PluginContext& context);
  explicit MpcController(MpcControllerOptions options);

  bool requiresModel() const override { return true; }
  /// Checks the half-spaces against the contact count (ConfigError at the entry) and forgets
  /// the previous plan.
  void reset(int dimension, int contact_count, int marker_count) override;
  Vector computeAction(const ControlInput& input) override;
  std::string lastStatus() const override { return status_; }
  Vector predictedFeatures() const override { return last_.predicted_kappa; }
  /// solve_ms, evaluations, constraints, active_constraints, strain_rows_pruned, budget_hit,
  /// infeasible_start (0/1), model_max_strain (the model's largest eps_0; NaN without a
  /// strain limit).
  std::vector<std::string> metricNames() const override;
  std::vector<double> lastMetrics() const override { return metrics_; }

  /// The last solve's full result (plan, prediction, solver figures).
  const MpcResult& lastResult() const { return last_; }
  /// The CPU-time split of the last computeAction() (benchmarks), all zero unless
  /// recordStageTimes(true) was called (each lap is a system call of about a microsecond).
  const MpcStageTimes& lastStageTimes() const { return stage_times_; }
  void recordStageTimes(bool on) { record_stage_times_ = on; }

 private:
  MpcProblem buildProblem(const ControlInput& input);

  MpcControllerOptions options_;
  MpcSolver solver_;
  Vector previous_plan_;
  MpcResult last_;
  std::vector<double> metrics_;
  std::string status_;
  Matrix jacobian_;
  MpcStageTimes stage_times_;
  bool record_stage_times_ = false;
};

}  // namespace softafford::mpc
