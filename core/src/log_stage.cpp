#include "log_stage.hpp"

#include <cstdio>
#include <filesystem>

namespace softafford::core {

LogStage::LogStage(bool enabled, const std::string& out_dir, const std::string& header)
    : out_dir_(out_dir) {
  if (!enabled) return;
  log_ = std::make_unique<AsyncLineWriter>((std::filesystem::path(out_dir) / "log.csv").string());
  log_->push(header);
}

void LogStage::write(const LogRow& row, const StageTimings& timings, int timed_stages,
                     const std::string& controller_status) {
  if (!log_) return;
  log_->push(formatLogRow(row, timings, timed_stages));
  if (controller_status.empty()) return;
  if (!status_) {
    status_ = std::make_unique<AsyncLineWriter>(
        (std::filesystem::path(out_dir_) / "controller_status.csv").string());
    status_->push("step,t,status");
  }
  char time[32];
  std::snprintf(time, sizeof(time), "%.9g", row.t);
  status_->push(std::to_string(row.step) + "," + time + "," + csvField(controller_status));
}

void LogStage::flush() {
  if (log_) log_->flush();
  if (status_) status_->flush();
}

std::string csvField(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') {
      out += "\"\"";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace softafford::core
