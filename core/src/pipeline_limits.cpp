#include "pipeline_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace softafford::core {
namespace {

/// min(max_action_norm, max_speed * dt) of those given; +inf when neither is.
double perStepBound(const Value& limits, double dt) {
  double bound = std::numeric_limits<double>::infinity();
  if (limits.has("max_speed")) bound = limits.getReal("max_speed") * dt;
  if (limits.has("max_action_norm")) bound = std::min(bound, limits.getReal("max_action_norm"));
  return bound;
}

}  // namespace

std::shared_ptr<const ParameterSchema> limitsSchema() {
  static const auto schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->real("max_action_norm")
        .unit("m")
        .optional()
        .greaterThan(0)
        .doc(
            "largest displacement of one contact in one control step; the per-step bound is "
            "min(max_action_norm, max_speed * dt) of those given (at least one is required)");
    s->real("max_speed")
        .unit("m/s")
        .optional()
        .greaterThan(0)
        .doc("largest speed of one contact: bounds each step's displacement by max_speed * dt");
    auto strain = std::make_shared<ParameterSchema>();
    strain->choice("measure", {"area_ratio", "max_stretch", "green"})
        .defaultValue("area_ratio")
        .doc("per-element strain measure");
    strain->real("min").defaultValue(0.0).doc("lower bound of the strain measure");
    strain->real("max").defaultValue(1.4).doc("upper bound of the strain measure");
    s->section("strain_limit", strain)
        .optional()
        .doc("tissue strain bounds given to controllers (e.g. det F <= 1.4)");
    s->real("sensor_timeout")
        .unit("s")
        .defaultValue(0.5)
        .greaterThan(0)
        .doc("stop every actuator when the newest marker frame is older than this");
    return s;
  }();
  return schema;
}

void checkLimits(const Value& root, std::vector<Diagnostic>& out) {
  const Value* limits = root.find("limits");
  const Value* dt = root.find("dt");
  if (!limits || !limits->isMap() || !dt || !dt->isNumber()) return;  // the schema reported it
  auto report = [&out](const ConfigError& e) {
    out.insert(out.end(), e.diagnostics().begin(), e.diagnostics().end());
  };
  if (!limits->has("max_action_norm") && !limits->has("max_speed")) {
    report(root.errorAt("limits",
                        "no bound on the contacts' motion: give max_action_norm (m per contact "
                        "per step) or max_speed (m/s), or both (the per-step bound is then "
                        "min(max_action_norm, max_speed * dt)), e.g. "
                        "`limits: {max_action_norm: 2.0e-4}`",
                        "pipeline"));
  } else if (limits->has("max_speed")) {
    const double per_step = limits->getReal("max_speed") * dt->asReal();
    if (!(per_step > 0.0) || (!std::isfinite(per_step) && !limits->has("max_action_norm")))
      report(limits->errorAt("max_speed",
                             "max_speed * dt = " + Value::formatReal(per_step) +
                                 " m is not a usable bound per step; give max_action_norm",
                             "pipeline"));
  }
  if (const Value* strain = limits->find("strain_limit"); strain && strain->isMap()) {
    const Value *lo = strain->find("min"), *hi = strain->find("max");
    if (lo && hi && lo->isNumber() && hi->isNumber() && !(lo->asReal() < hi->asReal()))
      report(strain->error("expected min < max, got min " + std::to_string(lo->asReal()) +
                               " and max " + std::to_string(hi->asReal()),
                           "pipeline"));
  }
}

ControlLimits readControlLimits(const Value& root) {
  const Value& section = root.at("limits");
  ControlLimits limits;
  limits.max_action_norm = perStepBound(section, root.getReal("dt"));
  if (const Value* strain = section.find("strain_limit"); strain && strain->isMap()) {
    StrainLimit limit;
    limit.measure = *strainMeasureFromName(strain->getString("measure"));
    limit.min = strain->getReal("min");
    limit.max = strain->getReal("max");
    limits.strain = limit;
  }
  return limits;
}

double readSensorTimeout(const Value& root) {
  return root.at("limits").getReal("sensor_timeout");
}

}  // namespace softafford::core
