#include "stage_sequence.hpp"

#include <chrono>
#include <filesystem>
#include <type_traits>

#include "affordance_scoring.hpp"
#include "run_log_format.hpp"

namespace softafford::core {
namespace {

/// The controller's plugin name, for messages.
std::string controllerName(const Pipeline& p) {
  for (const auto& [section, plugin] : p.plugins)
    if (section == "controller") return plugin;
  return "controller";
}

}  // namespace

const std::vector<std::string>& stageNames() {
  static const std::vector<std::string> names = {"sense",   "features", "control", "safety",
                                                 "actuate", "model",    "world",   "log"};
  return names;
}

StageSequence::StageSequence(Pipeline& p, const RunOptions& options, Logger& logger,
                             RunResult& result)
    : p_(p),
      result_(result),
      stop_(p.run.stop),
      timings_(stageNames()),
      control_(*p.controller, p.model.get(), p.features, p.limits, p.dt, p.dimension,
               p.contactCount(), p.markerCount()),
      reports_(*p.controller, controllerName(p), p.features.size()),
      log_(p.run.output.log, options.out_dir, logHeader(p, stageNames(), reports_.metricNames())),
      world_(p.world.get(), p.model.get(),
             p.limits.strain ? p.limits.strain->measure : StrainMeasure::AreaRatio,
             p.run.output.frames_every,
             (std::filesystem::path(options.out_dir) / "frames").string()),
      sense_(*p.sensor, p.marker_rest, p.dimension, p.sensor_timeout),
      latch_(p.run.target_frames),
      features_(p.features),
      safety_(p.dimension, p.contactCount(), p.limits.max_action_norm, p.limits.action_sets),
      actuate_(p.actuators, p.dimension, p.contact_rest),
      model_(p.model.get(), logger) {
  timings_.reserve(p.max_steps);
}

/// Runs `f`, then records its wall-clock time (ms) as `stage`'s (not when it throws).
template <class F>
decltype(auto) StageSequence::timed(Stage stage, F&& f) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto record = [&] {
    timings_.record(stage, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  };
  if constexpr (std::is_void_v<decltype(f())>) {
    f();
    record();
  } else {
    decltype(auto) value = f();
    record();
    return value;
  }
}

StepOutcome StageSequence::fault(std::string why) {
  fault_ = std::move(why);
  return StepOutcome::Fault;
}

void StageSequence::latchTargets(const Vector& s0) {
  const LatchedTargets& targets = features_.latch(s0);
  if (!p_.affordance) return;
  const AffordanceOutcome a = scoreAffordance(p_, s0, targets.kappa);
  result_.affordance_score = a.score;
  result_.affordance_unit = a.unit;
  result_.affordance_detail = a.detail;
}

StepOutcome StageSequence::step(int step, double t) {
  const SenseReading reading = timed(kSense, [&] { return sense_.read(t); });
  if (!reading.fault.empty()) return fault(reading.fault);
  // Targets from the first frame, or the mean of the first target_frames valid frames (no
  // action until then; these steps count toward max_steps).
  const bool latching = !latch_.latched();
  std::optional<Vector> s0;
  if (latching && !(s0 = latch_.offer(reading.frame, sense_.markers(), sense_.valid()))) {
    if (step >= p_.max_steps) return fault(latch_.notLatchedFault());
    world_.advanceTo(t + p_.dt);
    return StepOutcome::Continue;
  }
  const FeatureValues& f = timed(kFeatures, [&]() -> const FeatureValues& {
    if (latching) latchTargets(*s0);
    const FeatureValues& values = features_.evaluate(sense_.markers());
    if (latching) result_.initial_loss = values.loss;
    return values;
  });
  // The previous step's prediction against this measurement (none at the first step).
  const std::optional<double> tracking_error = reports_.track(f.kappa);
  const Vector& target = features_.targets().kappa;
  if (auto reason = stop_.check(f.kappa, target, f.loss, result_.initial_loss)) {
    result_.converged = true;
    result_.stop_reason = *reason;
    return StepOutcome::Done;
  }
  if (step >= p_.max_steps) {
    result_.converged = stop_.fixedDuration();
    result_.stop_reason = result_.converged ? "fixed_duration" : "max_steps";
    return StepOutcome::Done;
  }
  Vector action = timed(kControl, [&] {
    const Vector weights = features_.weights();
    Vector a = control_.compute(
        {step, t, sense_.markers(), sense_.valid(), f, target, weights, actuate_.toolPositions()});
    reports_.collect(*p_.controller);  // a bad prediction or metrics: a fault before acting
    return a;
  });
  const SafetyVerdict verdict = timed(kSafety, [&] { return safety_.apply(action); });
  result_.clamped_actions += verdict.clamped_contacts;
  if (!verdict.ok) return fault(verdict.fault);
  const std::string actuator_fault = timed(kActuate, [&] { return actuate_.command(action); });
  if (!actuator_fault.empty()) return fault(actuator_fault);
  control_.applied(action);
  ++result_.steps;
  timed(kModel, [&] { model_.step(action, step); });
  const std::optional<double> max_strain =
      timed(kWorld, [&] { return world_.afterStep(step, t, p_.dt, features_.targets().markers); });
  timed(kLog, [&] {
    reports_.record(tracking_error);
    log_.write(LogRow{step, t, f.loss, f.kappa, sense_.markers(), sense_.valid(), action,
                      max_strain, tracking_error, reports_.metrics()},
               timings_, kStageCount - 1, control_.status());
  });
  return StepOutcome::Continue;
}

void StageSequence::finish() {
  RunResult& r = result_;
  r.model_steps_at_fixed_budget = model_.fixedBudgetSteps();
  r.unconverged_model_steps = model_.unconvergedSteps();
  r.unconverged_world_steps = p_.world ? p_.world->unconvergedSteps() : 0;
  r.max_strain = world_.maxStrain();
  r.final_total_strain = world_.finalTotalStrain();
  r.final_loss = features_.values().loss;
  r.final_kappa = features_.values().kappa;
  const LatchedTargets& targets = features_.targets();
  r.target_kappa = targets.kappa;
  const int d = p_.dimension;
  if (targets.has_markers) r.marker_rmse_m = targets.markerRmse(sense_.markers(), d);
  if (const auto truth = p_.world ? p_.world->trueMarkerPositions() : std::nullopt;
      truth && truth->size() == p_.marker_rest.size() && targets.kappa.size() > 0) {
    r.true_final_kappa = p_.features.value(*truth);
    if (targets.has_markers) r.true_marker_rmse_m = targets.markerRmse(*truth, d);
  }
  r.tracking_error = reports_.trackingStats();
  for (std::size_t i = 0; i < reports_.metricNames().size(); ++i)
    r.controller_metrics.emplace_back(reports_.metricNames()[i], reports_.metricStats()[i]);
  for (int stage = 0; stage < kStageCount; ++stage)
    r.timing_ms.emplace_back(stageNames()[stage], timings_.stats(stage));
  log_.flush();
}

}  // namespace softafford::core
