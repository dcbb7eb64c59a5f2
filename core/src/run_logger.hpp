// The run's message log: every message to DIR/run.log, warnings and errors to stderr too.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "async_line_writer.hpp"
#include "softafford/log.hpp"

namespace softafford::core {

class RunLogger final : public Logger {
 public:
  explicit RunLogger(bool verbose = false) : verbose_(verbose) {}
  /// Starts writing to `path`; messages logged before are written first.
  void attachFile(const std::string& path);
  void log(LogLevel level, const std::string& source, const std::string& message) override;

 private:
  bool verbose_;
  std::mutex mutex_;
  std::vector<std::string> pending_;
  std::unique_ptr<AsyncLineWriter> file_;
};

}  // namespace softafford::core
