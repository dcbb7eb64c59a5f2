#include "run_loop.hpp"

#include <chrono>
#include <memory>

#include "interrupt_watcher.hpp"
#include "run_clock.hpp"
#include "softafford/interrupt.hpp"
#include "stage_sequence.hpp"

namespace softafford::core {
namespace {

using Clock = std::chrono::steady_clock;

/// Stops every actuator; never throws (each stop() is noexcept by contract).
void stopActuators(Pipeline& p) {
  for (auto& binding : p.actuators) binding.actuator->stop();
}
void stopAll(Pipeline& p) {
  stopActuators(p);
  p.sensor->stop();
}

}  // namespace

void requestStop(int signal) {
  recordInterruptRequest(signal);
}

RunResult runPipeline(Pipeline& p, const RunOptions& options, Logger& logger) {
  clearInterruptRequest();
  RunResult result;
  StageSequence stages(p, options, logger, result);
  std::unique_ptr<RunClock> own_clock;
  if (!options.clock) own_clock = options.realtime ? makeWallClock() : makeSimulatedClock();
  RunClock* clock = options.clock ? options.clock : own_clock.get();
  const bool clock_time = options.realtime || options.clock;

  auto fault = [&](const std::string& why) {
    stopAll(p);
    result.fault = true;
    result.stop_reason = "fault: " + why;
    logger.log(LogLevel::Error, "run", why + " (all actuators stopped)");
  };
  std::optional<double> stop_latency_ms;  // request -> actuators stopped by this thread
  auto interrupted = [&] {
    stopAll(p);
    stop_latency_ms = msSinceInterruptRequest();
    result.interrupted = true;
    result.interrupt_signal = interruptSignal();
    result.stop_reason = "interrupted";
  };

  // Stops the actuators within milliseconds of an interrupt, even inside a long step; the
  // control thread unwinds at its solvers' next check (softafford/interrupt.hpp).
  std::optional<InterruptWatcher> watcher(std::in_place, [&p] { stopActuators(p); });
  auto loop_start = Clock::now();
  try {
    // The sensor first: when it cannot be reached (RuntimeFault), no actuator was enabled.
    // A start that fails is a fault like any other: every actuator is stopped and the
    // summary says why.
    p.sensor->start();
    for (auto& binding : p.actuators) binding.actuator->start();
    clock->start();
    loop_start = Clock::now();
    stages.writeInitialFrame();
    for (int step = 0;; ++step) {
      if (!clock->waitForStep(step, p.dt)) ++result.deadline_overruns;
      const double t = clock_time ? clock->now() : step * p.dt;
      if (interruptRequested()) {
        interrupted();
        break;
      }
      const StepOutcome outcome = stages.step(step, t);
      if (outcome == StepOutcome::Fault) fault(stages.faultReason());
      if (outcome != StepOutcome::Continue) break;
    }
  } catch (const Interrupted&) {
    interrupted();
  } catch (const RuntimeFault& e) {
    fault(e.what());
  } catch (const ConfigError& e) {
    fault(e.what());
  } catch (const std::exception& e) {
    fault(std::string("unexpected error: ") + e.what());
  }
  if (!result.fault && !result.interrupted) stopAll(p);
  if (result.interrupted) {
    // Whichever stopped the actuators first: the watcher, or this thread at a solver's check.
    std::optional<double> latency = watcher->requestToStopMs();
    if (!latency || (stop_latency_ms && *stop_latency_ms < *latency)) latency = stop_latency_ms;
    logger.log(
        LogLevel::Warning, "run",
        "interrupted after " + std::to_string(result.steps) + " steps" +
            (latency ? "; actuators stopped " + std::to_string(*latency) + " ms after the request"
                     : std::string("; actuators stopped")));
  }
  watcher.reset();  // joined before the loop's state goes
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - loop_start).count();
  result.loop_rate_hz = elapsed_s > 0 ? result.steps / elapsed_s : 0.0;
  stages.finish();
  return result;
}

}  // namespace softafford::core
