// Columns and rows of log.csv.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pipeline.hpp"
#include "stage_timings.hpp"

namespace softafford::core {

/// One control step as logged.
struct LogRow {
  int step = 0;
  double t = 0.0;
  double loss = 0.0;
  Vector kappa;             ///< o
  Vector markers;           ///< d*e measured (held) marker positions
  std::vector<bool> valid;  ///< e
  Vector action;            ///< d*l filtered action
  std::optional<double> max_strain;
  /// |kappa measured at this step - kappa the controller predicted at the previous step|;
  /// none at the first step or when the controller predicts nothing (controller_reports.hpp).
  std::optional<double> tracking_error;
  std::vector<double> controller_metrics;  ///< one per metric name (NaN: not measured)
};

/// step,t,loss,kappa_<name>...,marker<i>_<x|y|z>...,marker<i>_valid...,action<c>_<x|y|z>...,
/// max_strain,tracking_error,controller.<metric>...,time_<stage>_ms... (stages before "log").
/// An empty cell: no value (max_strain without a world, tracking_error without a
/// prediction, a NaN metric).
std::string logHeader(const Pipeline& pipeline, const std::vector<std::string>& stages,
                      const std::vector<std::string>& controller_metrics);
/// The row, with the latest timing of the first `timed_stages` stages.
std::string formatLogRow(const LogRow& row, const StageTimings& timings, int timed_stages);

}  // namespace softafford::core
