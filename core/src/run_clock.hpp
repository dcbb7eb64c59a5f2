// The run's notion of time: simulated (as fast as possible) or wall-clock with deadlines.
#pragma once

#include <chrono>
#include <memory>

namespace softafford::core {

class RunClock {
 public:
  virtual ~RunClock() = default;
  /// Run time now, s since start().
  virtual double now() const = 0;
  virtual void start() = 0;
  /// Waits until the start of control step `step` (t = step * dt). Returns false when that
  /// deadline had already passed (an overrun, counted by the caller).
  virtual bool waitForStep(int step, double dt) = 0;
};

/// Time advances only through waitForStep: t = step * dt, never an overrun.
std::unique_ptr<RunClock> makeSimulatedClock();
/// Steady wall-clock time; waitForStep sleeps until the deadline.
std::unique_ptr<RunClock> makeWallClock();

}  // namespace softafford::core
