// The `adaptive` Controller plugin: the paper's model-free baseline (Navarro-Alarcon et al.,
// paper ref. [24]; setup.md "Adaptive baseline") around AdaptiveBaseline.
//
//   a = -gain J_hat^T dL/ds, each contact clipped to ControlInput::limits.max_action_norm
//   J_hat ((d*e) x (d*l), dimensionless) updated online from the observed marker motion and
//   the applied action (raw: the authors' k = 1e5 /m^2; normalized: Broyden's good update)
//
// requiresModel() is false: it never reads ControlInput::model, so a pipeline may omit
// `model:` (contacts and markers then come from the world's index_mesh).
// predictedFeatures() = kappa + dkappa/ds J_hat a (the paper's feature tracking error).
// A step whose markers were not all valid (now or at the previous step) gives no update of
// J_hat; a probe whose response is lost that way leaves its column at zero (the raw update
// then learns it slowly).
// Metrics (log.csv `controller.NAME`): updates (J_hat updates so far), estimate_residual_m
// (|ds - J_hat a| of the last motion, m, before its update), clipped_contacts, probing (1
// during the probing phase).
//
// Defaults and why (the findings of README.md): initial_estimate `probe` (setup.md's `ones`
// keeps every action on the all-ones direction and stalls), gain 1 (setup.md's 10 makes the
// loop e' = (I - gain Jk J_hat^T Q) e unstable where Jk J^T Q has eigenvalues above 0.2, as on
// multi_point_2d: a cycle at the action bound); the update is setup.md's (raw, k = 1e5 /m^2).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_baseline.hpp"
#include "softafford/controller.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"

namespace softafford::adaptive {

/// How J_hat starts.
enum class InitialEstimate {
  Ones,      ///< every entry initial_value (setup.md)
  Identity,  ///< initial_value times the rectangular identity
  Probe,     ///< zero, then measured by a probing phase of 2 d l steps
};

std::shared_ptr<const ParameterSchema> adaptiveSchema();

/// The settings a validated `controller:` section gives (ConfigError at the key otherwise).
AdaptiveSettings adaptiveSettingsFrom(const Value& params);

class AdaptiveController : public Controller {
 public:
  AdaptiveController(const Value& params, const PluginContext& context);
  explicit AdaptiveController(AdaptiveSettings settings);

  bool requiresModel() const override { return false; }
  void reset(int dimension, int contact_count, int marker_count) override;
  /// Throws RuntimeFault on inputs of the wrong size or without a bound to probe with.
  Vector computeAction(const ControlInput& input) override;
  std::string lastStatus() const override { return status_; }
  Vector predictedFeatures() const override { return predicted_; }
  std::vector<std::string> metricNames() const override;
  std::vector<double> lastMetrics() const override { return metrics_; }

  const AdaptiveBaseline& baseline() const { return baseline_; }

 private:
  AdaptiveSettings settings_;
  AdaptiveBaseline baseline_;
  Vector predicted_;
  std::vector<double> metrics_;
  std::string status_;
  bool previous_markers_valid_ = true;
};

}  // namespace softafford::adaptive
