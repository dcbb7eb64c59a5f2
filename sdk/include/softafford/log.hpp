// Logging from plugins: messages go to the run's log file and to stderr.
#pragma once

#include <string>

namespace softafford {

enum class LogLevel { Debug, Info, Warning, Error };

/// A sink for human-readable messages. Thread-safe; never blocks the control loop for long.
class Logger {
 public:
  virtual ~Logger() = default;
  virtual void log(LogLevel level, const std::string& source, const std::string& message) = 0;
  void info(const std::string& source, const std::string& m) { log(LogLevel::Info, source, m); }
  void warn(const std::string& source, const std::string& m) { log(LogLevel::Warning, source, m); }
};

/// A logger that writes to stderr (used when no run is active, e.g. in tests).
Logger& stderrLogger();

}  // namespace softafford
