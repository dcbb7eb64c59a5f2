// The run loop: sense -> features -> control -> safety filter -> actuate -> log, once per dt.
#pragma once

#include <optional>
#include <string>
#include <vector>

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
  std::string stop_reason;  ///< "loss_below", "feature_error_below", "loss_reduction",
                            ///< "max_steps", "fault: ...", "interrupted"
  int steps = 0;            ///< control actions applied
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
  int unconverged_model_steps = 0;
  double loop_rate_hz = 0.0;
  std::vector<std::pair<std::string, TimingStats>> timing_ms;

  /// 0 task achieved, 1 not achieved, 3 runtime fault.
  int exitStatus() const { return fault ? 3 : (converged ? 0 : 1); }
};

/// Runs the pipeline to a stop criterion, max_steps or a fault, writing log.csv (rows are
/// queued to a background writer: logging never blocks the loop). On a fault every actuator
/// is stopped before anything else happens. Does not write summary.json (see run_outputs).
RunResult runPipeline(Pipeline& pipeline, const RunOptions& options, Logger& logger);

/// Asks a running loop to stop (e.g. from a SIGINT handler); async-signal-safe.
void requestStop();

}  // namespace softafford::core
