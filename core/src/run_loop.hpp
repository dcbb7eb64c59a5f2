// The run loop: paces the control steps of a StageSequence (sense -> features -> control ->
// safety -> actuate -> model -> world -> log, stage_sequence.hpp), once per dt, and handles
// faults and interrupts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controller_reports.hpp"
#include "pipeline.hpp"
#include "stage_timings.hpp"

namespace softafford::core {

class RunClock;

struct RunOptions {
  std::string out_dir;    ///< where config.resolved.yaml, log.csv, summary.json go
  bool realtime = false;  ///< wall-clock pacing with deadline monitoring (default for the bench)
  /// If set, paces the loop instead of the clock `realtime` selects, and gives its run time
  /// (tests inject one to check pacing and overrun counting). Not owned.
  RunClock* clock = nullptr;
};

/// What happened, for summary.json and the exit status.
struct RunResult {
  bool converged = false;
  bool fault = false;
  bool interrupted = false;  ///< stopped by requestStop() (SIGINT/SIGTERM)
  int interrupt_signal = 0;  ///< the signal that interrupted it, 0 if none
  std::string stop_reason;   ///< "loss_below", "feature_error_below", "loss_reduction",
                             ///< "fixed_duration" (achieved), "max_steps" (not achieved),
                             ///< "fault: ...", "interrupted"
  int steps = 0;             ///< control actions applied
  double initial_loss = 0.0;
  double final_loss = 0.0;
  Vector final_kappa, target_kappa;
  std::optional<double> marker_rmse_m;
  /// A simulated world's true (noise-free) final markers: their features and target RMSE.
  std::optional<Vector> true_final_kappa;
  std::optional<double> true_marker_rmse_m;
  std::optional<double> max_strain;  ///< max over steps and elements
  std::optional<double> final_total_strain;
  std::optional<double> affordance_score;
  std::string affordance_unit, affordance_detail;
  int deadline_overruns = 0;
  int clamped_actions = 0;
  /// Model steps that failed to reach their solver's tolerance (a warning), and those that
  /// used the fixed iteration budget the configuration chose (SolveReport::fixed_budget).
  int unconverged_model_steps = 0;
  int unconverged_world_steps = 0;  ///< the world's substeps that did not converge
  int model_steps_at_fixed_budget = 0;
  double loop_rate_hz = 0.0;
  std::vector<std::pair<std::string, TimingStats>> timing_ms;
  /// log.csv's tracking_error over the logged steps that have one (summary.json's
  /// tracking_error_mean and tracking_error_steps).
  FigureStats tracking_error;
  /// Each controller metric (controller.hpp's metricNames()) over the logged steps where it
  /// is finite.
  std::vector<std::pair<std::string, FigureStats>> controller_metrics;

  /// 0 task achieved, 1 not achieved, 3 runtime fault, 128 + signal when interrupted (130
  /// for SIGINT, 143 for SIGTERM; 130 for a request without a signal).
  int exitStatus() const {
    if (interrupted) return 128 + (interrupt_signal > 0 ? interrupt_signal : 2);
    return fault ? 3 : (converged ? 0 : 1);
  }
};

/// Runs the pipeline to a stop criterion, max_steps or a fault, writing log.csv (rows are
/// queued to a background writer: logging never blocks the loop). On a fault every actuator
/// is stopped before anything else happens. Does not write summary.json (see run_outputs).
RunResult runPipeline(Pipeline& pipeline, const RunOptions& options, Logger& logger);

/// Asks a running loop to stop now (from the SIGINT/SIGTERM handler; `signal` 0 when not
/// from a signal); async-signal-safe. A watcher thread stops every actuator within
/// milliseconds, the control thread unwinds at its solvers' next interrupt check, and the
/// run ends with stop_reason "interrupted" (log.csv and summary.json written as usual).
void requestStop(int signal = 0);

}  // namespace softafford::core
