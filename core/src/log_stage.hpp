// The run loop's log stage: a row of log.csv per applied action, and the controller's
// status line in controller_status.csv when it reports one.
#pragma once

#include <memory>
#include <string>

#include "async_line_writer.hpp"
#include "run_log_format.hpp"
#include "stage_timings.hpp"

namespace softafford::core {

/// Both files are written by background threads (logging never blocks the loop):
/// - DIR/log.csv: `header`, then one row per write() (formatLogRow);
/// - DIR/controller_status.csv: `step,t,status`, one row per write() whose controller
///   status is non-empty, the status quoted as a CSV field. The file is created at the first
///   non-empty status: a controller that reports none (the default lastStatus()) leaves no
///   file, and log.csv is the same whatever the controller reports.
/// With `enabled` false (output.log: false) neither file is written.
class LogStage {
 public:
  LogStage(bool enabled, const std::string& out_dir, const std::string& header);
  /// Logs `row` with the latest timing of the first `timed_stages` stages.
  void write(const LogRow& row, const StageTimings& timings, int timed_stages,
             const std::string& controller_status);
  /// Blocks until every queued line is on disk.
  void flush();

 private:
  std::string out_dir_;
  std::unique_ptr<AsyncLineWriter> log_, status_;
};

/// `text` as one CSV field: quoted, inner quotes doubled, line breaks as spaces.
std::string csvField(const std::string& text);

}  // namespace softafford::core
