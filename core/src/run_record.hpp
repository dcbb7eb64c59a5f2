// What `softafford compare` and `softafford plot` read from a run directory (the --out
// directory of `softafford run`): summary.json, and config.resolved.yaml when present.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace softafford::core {

/// One controller figure of summary.json's `controller_metrics` (per step: mean, max, sum).
struct ControllerMetric {
  std::optional<double> mean, max, sum;
};

/// The figures of one run. Optional fields are empty when the run did not record them (null
/// in summary.json, or a key an older or different run does not write).
struct RunRecord {
  std::string dir;         ///< as given on the command line
  std::string name;        ///< summary.json `name`
  std::string controller;  ///< summary.json plugins.controller (else config.resolved.yaml's
                           ///< controller.plugin; "-" when neither names one)
  bool converged = false;
  std::string stop_reason;
  int steps = 0;
  double final_loss = 0.0;
  std::optional<double> max_strain;           ///< the world's true max strain in simulation
  std::string strain_measure;                 ///< summary.json strain_measure
  std::optional<double> strain_limit;         ///< config.resolved.yaml limits.strain_limit.max
  std::optional<double> strain_limit_min;     ///< ... limits.strain_limit.min
  std::optional<double> tracking_error_mean;  ///< summary.json tracking_error_mean
  std::optional<int> tracking_error_steps;    ///< summary.json tracking_error_steps
  std::optional<double> control_ms_mean;      ///< summary.json timing_ms.control.mean, ms
  std::map<std::string, ControllerMetric> controller_metrics;
  bool has_log = false;  ///< DIR/log.csv exists
};

/// Reads DIR/summary.json (required) and DIR/config.resolved.yaml (optional). Throws
/// ConfigError, located in the file where known, for a missing directory, a missing or
/// malformed summary.json, or a required field (converged, stop_reason, steps, final_loss)
/// missing or of the wrong type.
RunRecord readRunRecord(const std::string& dir);

}  // namespace softafford::core
