#include "run_clock.hpp"

#include <algorithm>
#include <thread>

#include "softafford/interrupt.hpp"

namespace softafford::core {
namespace {

class SimulatedClock final : public RunClock {
 public:
  double now() const override { return now_; }
  void start() override { now_ = 0.0; }
  bool waitForStep(int step, double dt) override {
    now_ = step * dt;
    return true;
  }

 private:
  double now_ = 0.0;
};

class WallClock final : public RunClock {
 public:
  double now() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void start() override { start_ = std::chrono::steady_clock::now(); }
  bool waitForStep(int step, double dt) override {
    const auto deadline = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>(step * dt));
    if (std::chrono::steady_clock::now() > deadline) return false;
    // In slices, so that an interrupt ends the wait within a millisecond.
    for (auto now = std::chrono::steady_clock::now(); now < deadline && !interruptRequested();
         now = std::chrono::steady_clock::now())
      std::this_thread::sleep_until(std::min(deadline, now + std::chrono::milliseconds(1)));
    return true;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

std::unique_ptr<RunClock> makeSimulatedClock() {
  return std::make_unique<SimulatedClock>();
}
std::unique_ptr<RunClock> makeWallClock() {
  return std::make_unique<WallClock>();
}

}  // namespace softafford::core
