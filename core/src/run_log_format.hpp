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
};

/// step,t,loss,kappa_<name>...,marker<i>_<x|y|z>...,marker<i>_valid...,action<c>_<x|y|z>...,
/// max_strain,time_<stage>_ms... (stages before "log").
std::string logHeader(const Pipeline& pipeline, const std::vector<std::string>& stages);
/// The row, with the latest timing of the first `timed_stages` stages.
std::string formatLogRow(const LogRow& row, const StageTimings& timings, int timed_stages);

}  // namespace softafford::core
