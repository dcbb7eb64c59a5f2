#include "run_loop.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "async_line_writer.hpp"
#include "interrupt_watcher.hpp"
#include "run_clock.hpp"
#include "run_log_format.hpp"
#include "safety_filter.hpp"
#include "softafford/interrupt.hpp"
#include "stop_criteria.hpp"
#include "target_average.hpp"

namespace softafford::core {
namespace {

enum Stage { kSense, kFeatures, kControl, kSafety, kActuate, kModel, kWorld, kLog, kStageCount };
const std::vector<std::string> kStageNames = {"sense",   "features", "control", "safety",
                                              "actuate", "model",    "world",   "log"};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Stops every actuator; never throws (each stop() is noexcept by contract).
void stopActuators(Pipeline& p) {
  for (auto& binding : p.actuators) binding.actuator->stop();
}
void stopAll(Pipeline& p) {
  stopActuators(p);
  p.sensor->stop();
}

/// Holds the last valid position of each marker (the rest position until first seen).
class MarkerHold {
 public:
  MarkerHold(const Vector& rest, int dimension)
      : held_(rest), dimension_(dimension), valid_(rest.size() / dimension, false) {}
  void update(const MarkerFrame& frame) {
    const int e = static_cast<int>(valid_.size());
    for (int i = 0; i < e; ++i) {
      valid_[i] = i < static_cast<int>(frame.valid.size()) && frame.valid[i];
      if (valid_[i])
        held_.segment(dimension_ * i, dimension_) =
            frame.positions.segment(dimension_ * i, dimension_);
    }
  }
  const Vector& positions() const { return held_; }
  const std::vector<bool>& valid() const { return valid_; }

 private:
  Vector held_;
  int dimension_;
  std::vector<bool> valid_;
};

std::optional<double> currentMaxStrain(Pipeline& p, StrainMeasure measure, double* total) {
  if (p.world) {
    if (auto strain = p.world->strain(measure)) {
      *total = strain->total_strain_energy;
      return strain->max_strain;
    }
    return std::nullopt;
  }
  if (!p.model) return std::nullopt;
  Vector per_element;
  p.model->strain(measure, per_element);
  *total = p.model->totalStrainEnergy();
  return per_element.size() ? std::optional<double>(per_element.maxCoeff()) : std::nullopt;
}

/// Scores the configured contacts with the affordance metric (static Jacobian of the model).
void scoreAffordance(Pipeline& p, const Vector& s, const Vector& target, RunResult& result) {
  const int d = p.dimension, l = p.contactCount();
  Matrix J;
  const SolveReport report = p.model->jacobian(JacobianMode::Static, J);
  if (!report.converged) throw RuntimeFault("affordance: Jacobian solve failed: " + report.message);
  const Matrix marker_jacobian = p.model->markerMatrix() * J;
  AffordanceQuery query;
  query.dimension = d;
  query.contact_nodes = p.contact_nodes;
  const Value& section = p.config.root.at("affordance");
  const double radius =
      section.has("action_radius") ? section.getReal("action_radius") : p.limits.max_action_norm;
  for (int j = 0; j < l; ++j) {
    query.marker_jacobians.push_back(marker_jacobian.middleCols(d * j, d));
    query.action_sets.push_back(ActionSet{radius, {}});
  }
  query.dkappa_ds = p.features.jacobian(s);
  query.kappa = p.features.value(s);
  query.kappa_target = target;
  query.weights = p.features.weights();
  const AffordanceScore score = p.affordance->score(query);
  result.affordance_score = score.score;
  result.affordance_unit = p.affordance->unit();
  result.affordance_detail = score.detail;
}

}  // namespace

void requestStop(int signal) {
  recordInterruptRequest(signal);
}

RunResult runPipeline(Pipeline& p, const RunOptions& options, Logger& logger) {
  clearInterruptRequest();
  RunResult result;
  const int d = p.dimension, l = p.contactCount();
  const Value& root = p.config.root;
  const bool write_log = root.at("output").getBool("log");
  const int frames_every = static_cast<int>(root.at("output").getInt("frames_every"));
  const StrainMeasure strain_measure =
      p.limits.strain ? p.limits.strain->measure : StrainMeasure::AreaRatio;
  // Built and checked with the pipeline (buildPipeline); a fresh copy per run.
  StopCriteria stop = p.stop ? *p.stop : StopCriteria(root.at("stop"), p.features.size());
  SafetyFilter filter(d, l, p.limits.max_action_norm);
  StageTimings timings(kStageNames);
  timings.reserve(p.max_steps);
  std::unique_ptr<AsyncLineWriter> log;
  if (write_log) {
    log = std::make_unique<AsyncLineWriter>(
        (std::filesystem::path(options.out_dir) / "log.csv").string());
    log->push(logHeader(p, kStageNames));
  }
  const std::string frames_dir = (std::filesystem::path(options.out_dir) / "frames").string();
  if (frames_every > 0 && p.world) std::filesystem::create_directories(frames_dir);

  std::unique_ptr<RunClock> own_clock;
  if (!options.clock) own_clock = options.realtime ? makeWallClock() : makeSimulatedClock();
  RunClock* clock = options.clock ? options.clock : own_clock.get();
  const bool clock_time = options.realtime || options.clock;
  p.controller->reset(d, l, p.markerCount());
  MarkerHold markers(p.marker_rest, d);
  Vector target, target_markers, previous_action = Vector::Zero(d * l);
  std::vector<bool> target_used;
  bool has_target_markers = false;
  Vector tool_positions = p.contact_rest;
  double last_frame_time = -std::numeric_limits<double>::infinity();
  TargetAverage target_average(static_cast<int>(root.getInt("target_frames")));
  bool latched = false;
  double loss = 0.0;
  Vector kappa;
  LogRow row;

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
  int step = 0;
  try {
    // The sensor first: when it cannot be reached (RuntimeFault), no actuator was enabled.
    // A start that fails is a fault like any other: every actuator is stopped and the
    // summary says why.
    p.sensor->start();
    for (auto& binding : p.actuators) binding.actuator->start();
    clock->start();
    loop_start = Clock::now();
    // Frame 0: the world before any action (the targets are not known yet).
    if (frames_every > 0 && p.world) p.world->writeFrame(frames_dir, 0, 0.0, Vector());
    for (step = 0;; ++step) {
      if (!clock->waitForStep(step, p.dt)) ++result.deadline_overruns;
      const double t = clock_time ? clock->now() : step * p.dt;
      if (interruptRequested()) {
        interrupted();
        break;
      }
      // Sense.
      auto t0 = Clock::now();
      const std::optional<MarkerFrame> frame = p.sensor->latest(t);
      if (frame) {
        markers.update(*frame);
        last_frame_time = frame->timestamp;
      }
      if (auto age = SafetyFilter::checkSensorAge(t, last_frame_time, p.sensor_timeout); !age.ok) {
        timings.record(kSense, msSince(t0));
        fault(age.fault);
        break;
      }
      const Vector& s = markers.positions();
      timings.record(kSense, msSince(t0));

      // Targets: from the first frame, or the mean of the first target_frames valid frames
      // (no action until then; these steps count toward max_steps).
      const bool latch = !latched;
      if (latch && target_average.frames() > 1 &&
          !(frame && target_average.add(*frame, s, markers.valid()))) {
        if (step >= p.max_steps) {
          fault("targets not latched: " + std::to_string(target_average.count()) + " of " +
                std::to_string(target_average.frames()) +
                " target_frames with every marker valid within max_steps");
          break;
        }
        if (p.world) p.world->advanceTo(t + p.dt);
        continue;
      }

      // Features.
      t0 = Clock::now();
      if (latch) {
        const Vector s0 = target_average.frames() > 1 ? target_average.mean() : s;
        target = p.features.target(s0);
        target_markers = s0;
        has_target_markers = p.features.targetMarkerPositions(s0, target_markers, target_used);
        if (p.affordance) scoreAffordance(p, s0, target, result);
        latched = true;
      }
      kappa = p.features.value(s);
      const Matrix dkappa_ds = p.features.jacobian(s);
      loss = p.features.loss(kappa, target);
      if (latch) result.initial_loss = loss;
      timings.record(kFeatures, msSince(t0));

      if (auto reason = stop.check(kappa, target, loss, result.initial_loss)) {
        result.converged = true;
        result.stop_reason = *reason;
        break;
      }
      if (step >= p.max_steps) {
        result.converged = stop.fixedDuration();
        result.stop_reason = result.converged ? "fixed_duration" : "max_steps";
        break;
      }

      // Control.
      t0 = Clock::now();
      ControlInput input;
      input.step = step;
      input.time = t;
      input.dt = p.dt;
      input.dimension = d;
      input.contact_count = l;
      input.markers = s;
      input.marker_valid = markers.valid();
      input.kappa = kappa;
      input.kappa_target = target;
      input.weights = p.features.weights();
      input.dkappa_ds = dkappa_ds;
      input.loss = loss;
      input.contact_positions = tool_positions;
      input.previous_action = previous_action;
      input.limits = p.limits;
      input.model = p.controller->requiresModel() ? p.model.get() : nullptr;
      Vector action = p.controller->computeAction(input);
      timings.record(kControl, msSince(t0));

      // Safety filter.
      t0 = Clock::now();
      const SafetyVerdict verdict = filter.apply(action);
      result.clamped_actions += verdict.clamped_contacts;
      timings.record(kSafety, msSince(t0));
      if (!verdict.ok) {
        fault(verdict.fault);
        break;
      }

      // Actuate.
      t0 = Clock::now();
      std::string actuator_fault;
      for (auto& binding : p.actuators) {
        Vector sub(d * static_cast<int>(binding.contacts.size()));
        for (std::size_t j = 0; j < binding.contacts.size(); ++j)
          sub.segment(d * j, d) = action.segment(d * binding.contacts[j], d);
        const ActuatorStatus status = binding.actuator->command(sub);
        if (!status.ok) {
          actuator_fault = binding.name + ": " + status.fault;
          break;
        }
        const Vector tools = binding.actuator->toolPositions();
        for (std::size_t j = 0; j < binding.contacts.size() && tools.size() == sub.size(); ++j)
          tool_positions.segment(d * binding.contacts[j], d) = tools.segment(d * j, d);
      }
      timings.record(kActuate, msSince(t0));
      if (!actuator_fault.empty()) {
        fault(actuator_fault);
        break;
      }
      previous_action = action;
      ++result.steps;

      // Model: mirrors the commanded motion so model-based controllers see it.
      t0 = Clock::now();
      if (p.model) {
        const SolveReport report = p.model->step(action);
        if (report.fixed_budget) {
          ++result.model_steps_at_fixed_budget;  // the configured budget: not a failure
        } else if (!report.converged && ++result.unconverged_model_steps == 1) {
          logger.warn("model", "step " + std::to_string(step) + " did not reach its tolerance (" +
                                   report.method + "): " + report.message +
                                   " (further ones are counted in "
                                   "summary.json: unconverged_model_steps)");
        }
      }
      timings.record(kModel, msSince(t0));

      // World.
      t0 = Clock::now();
      if (p.world) p.world->advanceTo(t + p.dt);
      double total_strain = 0.0;
      const std::optional<double> max_strain = currentMaxStrain(p, strain_measure, &total_strain);
      if (max_strain) {
        result.max_strain = std::max(result.max_strain.value_or(*max_strain), *max_strain);
        result.final_total_strain = total_strain;
      }
      if (frames_every > 0 && p.world && step % frames_every == 0)
        p.world->writeFrame(frames_dir, step + 1, t + p.dt,
                            target_markers);  // state after the step
      timings.record(kWorld, msSince(t0));

      // Log.
      t0 = Clock::now();
      if (log) {
        row = LogRow{step, t, loss, kappa, s, markers.valid(), action, max_strain};
        log->push(formatLogRow(row, timings, kStageCount - 1));
      }
      timings.record(kLog, msSince(t0));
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
  result.final_loss = loss;
  result.final_kappa = kappa;
  result.target_kappa = target;
  auto marker_rmse = [&](const Vector& s) -> std::optional<double> {
    double sum = 0.0;
    int used = 0;
    for (int i = 0; i < p.markerCount(); ++i) {
      if (i < static_cast<int>(target_used.size()) && !target_used[i]) continue;
      sum += (s.segment(d * i, d) - target_markers.segment(d * i, d)).squaredNorm();
      ++used;
    }
    return used > 0 ? std::optional<double>(std::sqrt(sum / used)) : std::nullopt;
  };
  if (has_target_markers) result.marker_rmse_m = marker_rmse(markers.positions());
  if (const auto truth = p.world ? p.world->trueMarkerPositions() : std::nullopt;
      truth && truth->size() == p.marker_rest.size() && target.size() > 0) {
    result.true_final_kappa = p.features.value(*truth);
    if (has_target_markers) result.true_marker_rmse_m = marker_rmse(*truth);
  }
  for (int stage = 0; stage < kStageCount; ++stage)
    result.timing_ms.emplace_back(kStageNames[stage], timings.stats(stage));
  if (log) log->flush();
  return result;
}

}  // namespace softafford::core
