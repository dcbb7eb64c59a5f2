#include "interrupt_watcher.hpp"

#include <time.h>

#include <chrono>

#include "softafford/interrupt.hpp"

namespace softafford::core {
namespace {

std::atomic<std::int64_t> g_request_ns{-1};
std::atomic<int> g_request_signal{0};

std::int64_t monotonicNs() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe (POSIX)
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

}  // namespace

void recordInterruptRequest(int signal) noexcept {
  std::int64_t unset = -1;
  g_request_ns.compare_exchange_strong(unset, monotonicNs());  // the first request counts
  g_request_signal.store(signal);
  requestInterrupt();
}

int interruptSignal() noexcept {
  return g_request_signal.load();
}

std::optional<double> msSinceInterruptRequest() noexcept {
  const std::int64_t requested = g_request_ns.load();
  if (requested < 0) return std::nullopt;
  return static_cast<double>(monotonicNs() - requested) * 1e-6;
}

void clearInterruptRequest() noexcept {
  clearInterrupt();
  g_request_ns.store(-1);
  g_request_signal.store(0);
}

InterruptWatcher::InterruptWatcher(std::function<void()> on_interrupt)
    : on_interrupt_(std::move(on_interrupt)), thread_([this] { watch(); }) {}

InterruptWatcher::~InterruptWatcher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void InterruptWatcher::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!done_) {
    if (interruptRequested()) {
      lock.unlock();
      on_interrupt_();
      stopped_ns_.store(monotonicNs());
      return;
    }
    wake_.wait_for(lock, std::chrono::milliseconds(1));
  }
}

std::optional<double> InterruptWatcher::requestToStopMs() const {
  const std::int64_t stopped = stopped_ns_.load(), requested = g_request_ns.load();
  if (stopped < 0 || requested < 0) return std::nullopt;
  return static_cast<double>(stopped - requested) * 1e-6;
}

}  // namespace softafford::core
