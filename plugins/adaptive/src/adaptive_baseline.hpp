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
//
// Optional probing phase (`probe`): J_hat starts at zero and the first 2 d l steps apply
// +probe_size and then -probe_size along each action coordinate i in turn (the tissue ends
// where it started); column i of J_hat becomes (ds_+ - ds_-) / (2 probe_size), a central
// difference of the plant's response that averages the marker noise of two motions and the
// lag of a dynamic plant. Then the law above runs, J_hat refined by the chosen update.
#pragma once

#include <limits>

#include "broyden_estimator.hpp"
#include "softafford/types.hpp"

namespace softafford::adaptive {

struct AdaptiveSettings {
  double gain = 10.0;             ///< dimensionless
  double max_action_norm = 2e-4;  ///< m per contact per step (> 0; infinity: no bound)
  BroydenSettings estimator;
  bool probe = false;       ///< probing phase instead of the estimator's initial J_hat
  double probe_size = 0.0;  ///< m per probe (> 0); 0: max_action_norm
};

/// -gain J^T dL/ds with each contact's block (d entries) clipped to norm max_norm;
/// `clipped` (if given) counts the contacts that were clipped.
Vector adaptiveAction(const Matrix& J_hat, const Vector& dL_ds, double gain, double max_norm,
                      int dimension, int* clipped = nullptr);

class AdaptiveBaseline {
 public:
  explicit AdaptiveBaseline(AdaptiveSettings settings = {});

  /// Forgets the history; J_hat back to its initial value, (d*e) x (d*l).
  void reset(int dimension, int contact_count, int marker_count);
  /// The per-contact bound from now on (m per step, > 0; infinity: none).
  void setMaxActionNorm(double bound);

  struct Step {
    Vector action;           ///< d*l, m
    Vector predicted_kappa;  ///< o
    bool updated = false;    ///< J_hat was updated this step (by the law's update or a probe)
    bool probing = false;    ///< this step's action is a probe
    int clipped = 0;         ///< contacts whose law action was clipped to the bound
    /// |ds - J_hat a| (m) of the last motion with the J_hat before this step's update;
    /// NaN without one (first step, skipped update, probing)
    double residual = std::numeric_limits<double>::quiet_NaN();
  };
  /// `markers` s (d*e, m), `previous_action` (d*l, m; ignored at the first step), kappa (o),
  /// dkappa_ds (o x (d*e)), dL_ds (d*e). std::invalid_argument on wrong sizes.
  Step step(const Vector& markers, const Vector& previous_action, const Vector& kappa,
            const Matrix& dkappa_ds, const Vector& dL_ds);

  const Matrix& jacobianEstimate() const { return estimator_.jacobian(); }
  /// J_hat updates so far (law updates and completed probe columns).
  int updates() const { return updates_; }
  /// Steps the probing phase takes (0 without one).
  int probeSteps() const { return settings_.probe ? 2 * static_cast<int>(action_size_) : 0; }

 private:
  double probeSize() const;
  /// Records the response to the last probe; the probe action of step `probe_step_`.
  Vector probeStep(const Vector& ds, bool has_ds);

  AdaptiveSettings settings_;
  BroydenEstimator estimator_;
  int dimension_ = 2;
  Index action_size_ = 0;
  bool has_previous_ = false;
  Vector previous_markers_;
  int updates_ = 0;
  int probe_step_ = 0;  // probe steps taken
  Vector probe_plus_;   // ds of the + probe of the current coordinate
};

}  // namespace softafford::adaptive
