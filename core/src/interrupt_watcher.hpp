// The core's side of interrupts: the request from a signal handler, and a watcher thread
// that stops the actuators at once while the control thread may be inside a long step.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace softafford::core {

/// Records the request time (CLOCK_MONOTONIC) and `signal` (0: not from a signal), then
/// sets softafford::requestInterrupt(). Async-signal-safe.
void recordInterruptRequest(int signal) noexcept;
/// The signal of the last request (0 if none or not from a signal).
int interruptSignal() noexcept;
/// Milliseconds since the recorded request (nullopt if none was recorded).
std::optional<double> msSinceInterruptRequest() noexcept;
/// Clears the request (softafford::clearInterrupt()) and its record.
void clearInterruptRequest() noexcept;

/// While alive, a thread polls softafford::interruptRequested() every millisecond and, the
/// first time it is set, calls `on_interrupt` once (the run loop passes "stop every
/// actuator", which must be thread-safe: see Actuator::stop()).
class InterruptWatcher {
 public:
  explicit InterruptWatcher(std::function<void()> on_interrupt);
  ~InterruptWatcher();  ///< ends and joins the thread
  InterruptWatcher(const InterruptWatcher&) = delete;
  InterruptWatcher& operator=(const InterruptWatcher&) = delete;

  /// Milliseconds from the recorded request to the return of on_interrupt, once it fired
  /// (nullopt before, or for a request without a recorded time).
  std::optional<double> requestToStopMs() const;

 private:
  void watch();
  std::function<void()> on_interrupt_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::atomic<std::int64_t> stopped_ns_{-1};
  std::thread thread_;
};

}  // namespace softafford::core
