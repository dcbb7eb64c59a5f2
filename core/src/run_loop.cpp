#include "run_loop.hpp"

#include <chrono>
#include <filesystem>
#include <memory>

#include "actuate_stage.hpp"
#include "affordance_scoring.hpp"
#include "control_stage.hpp"
#include "feature_stage.hpp"
#include "interrupt_watcher.hpp"
#include "log_stage.hpp"
#include "model_stage.hpp"
#include "run_clock.hpp"
#include "run_log_format.hpp"
#include "safety_filter.hpp"
#include "sense_stage.hpp"
#include "softafford/interrupt.hpp"
#include "target_latch.hpp"
#include "world_stage.hpp"

namespace softafford::core {
namespace {

enum Stage { kSense, kFeatures, kControl, kSafety, kActuate, kModel, kWorld, kLog, kStageCount };
const std::vector<std::string> kStageNames = {"sense",   "features", "control", "safety",
                                              "actuate", "model",    "world",   "log"};

using Clock = std::chrono::steady_clock;

/// Times one stage at a time into the run's StageTimings (ms).
class StageTimer {
 public:
  explicit StageTimer(StageTimings& timings) : timings_(timings) {}
  void start() { t0_ = Clock::now(); }
  void stop(Stage stage) {
    timings_.record(stage, std::chrono::duration<double, std::milli>(Clock::now() - t0_).count());
  }

 private:
  StageTimings& timings_;
  Clock::time_point t0_;
};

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
  const int d = p.dimension, l = p.contactCount();
  const RunSettings& settings = p.run;
  StopCriteria stop = settings.stop;  // a fresh copy per run (it counts held steps)
  StageTimings timings(kStageNames);
  timings.reserve(p.max_steps);
  StageTimer timer(timings);
  LogStage log(settings.output.log, options.out_dir, logHeader(p, kStageNames));
  WorldStage world(p.world.get(), p.model.get(),
                   p.limits.strain ? p.limits.strain->measure : StrainMeasure::AreaRatio,
                   settings.output.frames_every,
                   (std::filesystem::path(options.out_dir) / "frames").string());
  std::unique_ptr<RunClock> own_clock;
  if (!options.clock) own_clock = options.realtime ? makeWallClock() : makeSimulatedClock();
  RunClock* clock = options.clock ? options.clock : own_clock.get();
  const bool clock_time = options.realtime || options.clock;
  ControlStage control(*p.controller, p.model.get(), p.limits, p.dt, d, l, p.markerCount());
  SenseStage sense(*p.sensor, p.marker_rest, d, p.sensor_timeout);
  TargetLatch latch(settings.target_frames);
  FeatureStage features(p.features);
  SafetyFilter safety(d, l, p.limits.max_action_norm);
  ActuateStage actuate(p.actuators, d, p.contact_rest);
  ModelStage model(p.model.get(), logger);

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
    world.writeInitialFrame();
    for (int step = 0;; ++step) {
      if (!clock->waitForStep(step, p.dt)) ++result.deadline_overruns;
      const double t = clock_time ? clock->now() : step * p.dt;
      if (interruptRequested()) {
        interrupted();
        break;
      }
      timer.start();
      const SenseReading reading = sense.read(t);
      timer.stop(kSense);
      if (!reading.fault.empty()) {
        fault(reading.fault);
        break;
      }
      // Targets from the first frame, or the mean of the first target_frames valid frames
      // (no action until then; these steps count toward max_steps).
      const bool latching = !latch.latched();
      std::optional<Vector> s0;
      if (latching && !(s0 = latch.offer(reading.frame, sense.markers(), sense.valid()))) {
        if (step >= p.max_steps) {
          fault(latch.notLatchedFault());
          break;
        }
        world.advanceTo(t + p.dt);
        continue;
      }
      timer.start();
      if (latching) {
        const LatchedTargets& targets = features.latch(*s0);
        if (p.affordance) {
          const AffordanceOutcome a = scoreAffordance(p, *s0, targets.kappa);
          result.affordance_score = a.score;
          result.affordance_unit = a.unit;
          result.affordance_detail = a.detail;
        }
      }
      const FeatureValues& f = features.evaluate(sense.markers());
      if (latching) result.initial_loss = f.loss;
      timer.stop(kFeatures);
      const Vector& target = features.targets().kappa;
      if (auto reason = stop.check(f.kappa, target, f.loss, result.initial_loss)) {
        result.converged = true;
        result.stop_reason = *reason;
        break;
      }
      if (step >= p.max_steps) {
        result.converged = stop.fixedDuration();
        result.stop_reason = result.converged ? "fixed_duration" : "max_steps";
        break;
      }
      timer.start();
      const Vector weights = features.weights();
      Vector action = control.compute(
          {step, t, sense.markers(), sense.valid(), f, target, weights, actuate.toolPositions()});
      timer.stop(kControl);
      timer.start();
      const SafetyVerdict verdict = safety.apply(action);
      result.clamped_actions += verdict.clamped_contacts;
      timer.stop(kSafety);
      if (!verdict.ok) {
        fault(verdict.fault);
        break;
      }
      timer.start();
      const std::string actuator_fault = actuate.command(action);
      timer.stop(kActuate);
      if (!actuator_fault.empty()) {
        fault(actuator_fault);
        break;
      }
      control.applied(action);
      ++result.steps;
      timer.start();
      model.step(action, step);
      timer.stop(kModel);
      timer.start();
      const std::optional<double> max_strain =
          world.afterStep(step, t, p.dt, features.targets().markers);
      timer.stop(kWorld);
      timer.start();
      log.write(
          LogRow{step, t, f.loss, f.kappa, sense.markers(), sense.valid(), action, max_strain},
          timings, kStageCount - 1, control.status());
      timer.stop(kLog);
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
  result.model_steps_at_fixed_budget = model.fixedBudgetSteps();
  result.unconverged_model_steps = model.unconvergedSteps();
  result.max_strain = world.maxStrain();
  result.final_total_strain = world.finalTotalStrain();
  result.final_loss = features.values().loss;
  result.final_kappa = features.values().kappa;
  const LatchedTargets& targets = features.targets();
  result.target_kappa = targets.kappa;
  if (targets.has_markers) result.marker_rmse_m = targets.markerRmse(sense.markers(), d);
  if (const auto truth = p.world ? p.world->trueMarkerPositions() : std::nullopt;
      truth && truth->size() == p.marker_rest.size() && targets.kappa.size() > 0) {
    result.true_final_kappa = p.features.value(*truth);
    if (targets.has_markers) result.true_marker_rmse_m = targets.markerRmse(*truth, d);
  }
  for (int stage = 0; stage < kStageCount; ++stage)
    result.timing_ms.emplace_back(kStageNames[stage], timings.stats(stage));
  log.flush();
  return result;
}

}  // namespace softafford::core
