// Interrupt requests: how a long operation learns that the run must stop now.
//
// The core owns the signals: on SIGINT or SIGTERM during `softafford run` it sets the
// process-wide request below, and a watcher thread of the run loop commands every
// actuator's stop() within milliseconds. Plugins only poll: every loop that can run for
// long (world substeps, Newton, CG/MINRES and local/global iterations, MPC solves) calls
// throwIfInterrupted() (or interruptRequested()) once per iteration and abandons its work,
// so that the control thread returns to the run loop at the solver's next iteration. The
// loop then ends with stop_reason "interrupted" and writes log.csv and summary.json.
#pragma once

#include <string>

#include "softafford/config_error.hpp"
#include "softafford/export.hpp"

namespace softafford {

/// True once an interrupt has been requested in this process and not cleared. One relaxed
/// atomic load: cheap enough for every iteration of a solver. Thread-safe.
SOFTAFFORD_API bool interruptRequested() noexcept;
/// Requests an interrupt. Async-signal-safe (a lock-free atomic store): the core calls it
/// from its signal handler; tests call it directly.
SOFTAFFORD_API void requestInterrupt() noexcept;
/// Clears the request (the run loop does at the start of each run).
SOFTAFFORD_API void clearInterrupt() noexcept;

/// Thrown by a long operation that stopped because an interrupt was requested. A
/// RuntimeFault, so code that handles faults also unwinds on it; the run loop catches it
/// first and reports "interrupted" rather than a fault.
class SOFTAFFORD_API Interrupted : public RuntimeFault {
 public:
  /// `where`: what was abandoned, e.g. "pd: Newton iteration 3".
  explicit Interrupted(const std::string& where);
  ~Interrupted() override;
};

/// Throws Interrupted("<where>: interrupted") if an interrupt has been requested.
inline void throwIfInterrupted(const char* where) {
  if (interruptRequested()) throw Interrupted(where);
}

}  // namespace softafford
