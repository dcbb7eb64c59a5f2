// AdaptiveBaseline: the paper's model-free comparison controller (ref. [24], setup.md
// "Adaptive baseline"), independent of the plugin interface. It never reads a model.
//
// Each control step, from what ControlInput carries:
//   1. if a previous step exists: J_hat updated (BroydenEstimator) from ds = s - s_prev and
//      the action applied since (ControlInput::previous_action, after the core's filter);
//   2. action  a = -gain J_hat^T dL/ds  (d*l, m; dL/ds = dkappa/ds^T Q (kappa - kappa*), in
//      m for a loss in m^2, gain dimensionless: setup.md gain 10), each contact's
//      displacement clipped to norm max_action_norm (m per step; setup.md 2e-4 m);
//   3. one-step prediction  kappa_pred = kappa + dkappa/ds J_hat a  (o), for tracking_error.
#pragma once

#include "broyden_estimator.hpp"
#include "softafford/types.hpp"

namespace softafford::adaptive {

struct AdaptiveSettings {
  double gain = 10.0;             ///< dimensionless
  double max_action_norm = 2e-4;  ///< m per contact per step (> 0)
  BroydenSettings estimator;
};

/// -gain J^T dL/ds with each contact's block (d entries) clipped to norm max_norm.
Vector adaptiveAction(const Matrix& J_hat, const Vector& dL_ds, double gain, double max_norm,
                      int dimension);

class AdaptiveBaseline {
 public:
  explicit AdaptiveBaseline(AdaptiveSettings settings = {});

  /// Forgets the history; J_hat back to its initial value, (d*e) x (d*l).
  void reset(int dimension, int contact_count, int marker_count);

  struct Step {
    Vector action;           ///< d*l, m
    Vector predicted_kappa;  ///< o
    bool updated = false;    ///< J_hat was updated this step
  };
  /// `markers` s (d*e, m), `previous_action` (d*l, m; ignored at the first step), kappa (o),
  /// dkappa_ds (o x (d*e)), dL_ds (d*e). std::invalid_argument on wrong sizes.
  Step step(const Vector& markers, const Vector& previous_action, const Vector& kappa,
            const Matrix& dkappa_ds, const Vector& dL_ds);

  const Matrix& jacobianEstimate() const { return estimator_.jacobian(); }
  int updates() const { return updates_; }

 private:
  AdaptiveSettings settings_;
  BroydenEstimator estimator_;
  int dimension_ = 2;
  bool has_previous_ = false;
  Vector previous_markers_;
  int updates_ = 0;
};

}  // namespace softafford::adaptive
