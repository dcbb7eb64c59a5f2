#include "softafford/log.hpp"

#include <cstdio>
#include <mutex>

namespace softafford {
namespace {
class StderrLogger final : public Logger {
 public:
  void log(LogLevel level, const std::string& source, const std::string& message) override {
    static const char* const kNames[] = {"debug", "info", "warning", "error"};
    std::lock_guard<std::mutex> lock(mutex_);
    std::fprintf(stderr, "[%s] %s: %s\n", kNames[static_cast<int>(level)], source.c_str(),
                 message.c_str());
  }

 private:
  std::mutex mutex_;
};
}  // namespace

Logger& stderrLogger() {
  static StderrLogger logger;
  return logger;
}

}  // namespace softafford
