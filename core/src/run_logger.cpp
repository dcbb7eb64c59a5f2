#include "run_logger.hpp"

#include <cstdio>

namespace softafford::core {

void RunLogger::attachFile(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  file_ = std::make_unique<AsyncLineWriter>(path);
  for (auto& line : pending_) file_->push(std::move(line));
  pending_.clear();
}

void RunLogger::log(LogLevel level, const std::string& source, const std::string& message) {
  static const char* const kNames[] = {"debug", "info", "warning", "error"};
  const std::string line =
      std::string("[") + kNames[static_cast<int>(level)] + "] " + source + ": " + message;
  if (verbose_ || level >= LogLevel::Warning) std::fprintf(stderr, "%s\n", line.c_str());
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_) {
    file_->push(line);
  } else {
    pending_.push_back(line);
  }
}

}  // namespace softafford::core
