#include "adaptive_controller.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "softafford/config_error.hpp"

namespace softafford::adaptive {
namespace {

enum class UpdateLaw { Raw, Normalized };
constexpr auto kUpdateLaws =
    choiceTable<UpdateLaw>({{"raw", UpdateLaw::Raw}, {"normalized", UpdateLaw::Normalized}});
constexpr auto kInitialEstimates =
    choiceTable<InitialEstimate>({{"ones", InitialEstimate::Ones},
                                  {"identity", InitialEstimate::Identity},
                                  {"probe", InitialEstimate::Probe}});

constexpr const char* kPlugin = "adaptive";

}  // namespace

std::shared_ptr<const ParameterSchema> adaptiveSchema() {
  auto schema = std::make_shared<ParameterSchema>();
  schema->real("gain").unit("").defaultValue(1.0).greaterThan(0.0).doc(
      "a = -gain J_hat^T dL/ds (dL/ds in m for a loss in m^2). setup.md's 10 makes the loop "
      "unstable where dkappa/ds J J^T Q has eigenvalues above 0.2 (multi_point_2d then ends "
      "near the target in a cycle at the action bound); 1 converges on the shipped pipelines");
  schema->choice("update", kUpdateLaws, UpdateLaw::Raw)
      .doc(
          "raw: the authors' J <- J + k (ds - J a) a^T (k in 1/m^2); normalized: "
          "J <- J + k (ds - J a) a^T / |a|^2 (k in (0, 2), 1 = Broyden's good update; "
          "sensitive to marker noise when |a| is small, see update_min_action)");
  schema->real("update_gain")
      .optional()
      .greaterThan(0.0)
      .doc(
          "k of the update: 1/m^2 for raw (default 1e5, setup.md), dimensionless in (0, 2) "
          "for normalized (default 1)");
  schema->real("update_min_action")
      .unit("m")
      .defaultValue(1e-12)
      .min(0.0)
      .doc("updates with an applied action of norm at most this are skipped (no information)");
  schema->choice("initial_estimate", kInitialEstimates, InitialEstimate::Probe)
      .doc(
          "J_hat at the start: ones (every entry initial_value, setup.md: the actions then "
          "never leave the all-ones direction and the loss stalls), identity (initial_value "
          "times I), probe (2 d l steps of +-probe_size along each action coordinate, J_hat "
          "measured by central differences)");
  schema->real("initial_value")
      .unit("")
      .defaultValue(1.0)
      .doc("entries of J_hat for initial_estimate ones, or its diagonal for identity");
  schema->real("probe_size")
      .unit("m")
      .optional()
      .greaterThan(0.0)
      .doc(
          "displacement of each probe (initial_estimate probe); default the pipeline's "
          "limits.max_action_norm. Larger than that, the safety filter would clamp it");
  return schema;
}

AdaptiveSettings adaptiveSettingsFrom(const Value& params) {
  AdaptiveSettings s;
  s.gain = params.getReal("gain");
  const UpdateLaw law = kUpdateLaws.read(params, "update", kPlugin);
  s.estimator.normalized = law == UpdateLaw::Normalized;
  if (params.has("update_gain")) {
    s.estimator.gain = params.getReal("update_gain");
    if (s.estimator.normalized && !(s.estimator.gain < 2.0))
      throw params.errorAt("update_gain",
                           "expected < 2 for update: normalized (the estimate's error grows "
                           "along the action otherwise), got " +
                               Value::formatReal(s.estimator.gain),
                           kPlugin);
  } else {
    s.estimator.gain = s.estimator.normalized ? 1.0 : 1e5;
  }
  s.estimator.min_action_norm = params.getReal("update_min_action");
  const InitialEstimate initial = kInitialEstimates.read(params, "initial_estimate", kPlugin);
  s.estimator.initial_value = params.getReal("initial_value");
  s.estimator.initial_identity = initial == InitialEstimate::Identity;
  s.probe = initial == InitialEstimate::Probe;
  if (params.has("probe_size")) {
    if (!s.probe)
      throw params.errorAt("probe_size", "applies to initial_estimate: probe only", kPlugin);
    s.probe_size = params.getReal("probe_size");
  }
  // The bound comes from the pipeline's limits at each step (ControlInput::limits).
  s.max_action_norm = std::numeric_limits<double>::infinity();
  return s;
}

AdaptiveController::AdaptiveController(const Value& params, const PluginContext& context)
    : AdaptiveController(adaptiveSettingsFrom(params)) {
  (void)context;
}

AdaptiveController::AdaptiveController(AdaptiveSettings settings)
    : settings_(settings), baseline_(settings) {}

void AdaptiveController::reset(int dimension, int contact_count, int marker_count) {
  baseline_ = AdaptiveBaseline(settings_);
  baseline_.reset(dimension, contact_count, marker_count);
  predicted_.resize(0);
  previous_markers_valid_ = true;
  metrics_.assign(metricNames().size(), std::numeric_limits<double>::quiet_NaN());
  status_.clear();
}

std::vector<std::string> AdaptiveController::metricNames() const {
  return {"updates", "estimate_residual_m", "clipped_contacts", "probing"};
}

Vector AdaptiveController::computeAction(const ControlInput& input) {
  // The pipeline's per-step bound (0 only in a hand-built input: no bound).
  const double bound = input.limits.max_action_norm > 0.0 ? input.limits.max_action_norm
                                                          : std::numeric_limits<double>::infinity();
  AdaptiveBaseline::Step step;
  try {
    baseline_.setMaxActionNorm(bound);
    // A marker not seen now or at the last step holds an old position: its motion is not
    // the plant's, so that step gives no update (an empty previous action).
    bool all_valid = true;
    for (bool valid : input.marker_valid) all_valid = all_valid && valid;
    const bool motion_valid = all_valid && previous_markers_valid_;
    previous_markers_valid_ = all_valid;
    step = baseline_.step(input.markers, motion_valid ? input.previous_action : Vector(),
                          input.kappa, input.dkappa_ds, input.lossGradientMarkers());
  } catch (const std::invalid_argument& e) {
    throw RuntimeFault(e.what());
  }
  if (!step.action.allFinite())
    throw RuntimeFault("adaptive: the action is not finite (the Jacobian estimate diverged)");
  predicted_ = step.predicted_kappa;
  metrics_ = {static_cast<double>(baseline_.updates()), step.residual,
              static_cast<double>(step.clipped), step.probing ? 1.0 : 0.0};
  char text[160];
  std::snprintf(text, sizeof(text), "%s|J_hat| %.3e, residual %.3e m, %d/%d clipped to %.2e m",
                step.probing ? "probing, " : "", baseline_.jacobianEstimate().norm(), step.residual,
                step.clipped, input.contact_count, bound);
  status_ = text;
  return step.action;
}

}  // namespace softafford::adaptive
