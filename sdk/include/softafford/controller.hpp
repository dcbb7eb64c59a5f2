// Controller: chooses this step's contact displacements.
//
// Model-free controllers (requiresModel() == false) get no model: ControlInput::model is
// null, and they must work from markers, features and their own memory alone. Model-based
// controllers get the pipeline's deformation model as a ModelQuery (model_query.hpp), already
// stepped by the core with every action that was applied, so its state mirrors the commanded
// motion. Through it they read the state, contacts and markers (markerMatrix() = Phi) and ask
// for Jacobians, VJPs and strains; the type has no step(), solveStatic(), reset(), setState()
// or setContacts(), so `input.model->step(a)` does not compile (a stepped model would drift
// from the plant). Do not cast it back to a DeformationModel.
//
// `limits` is the pipeline's `limits:` section; max_action_norm there is the per-step bound
// min(max_action_norm, max_speed * dt). The safety filter clamps every action to it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "softafford/action_set.hpp"
#include "softafford/feature_function.hpp"
#include "softafford/model_query.hpp"
#include "softafford/strain.hpp"
#include "softafford/types.hpp"

namespace softafford {

struct ControlLimits {
  double max_action_norm = 0.0;       ///< m per contact per step, the bound above (0: none)
  std::optional<StrainLimit> strain;  ///< limits.strain_limit, if the task sets one
  /// Each contact's action set (l entries, contact order), or empty: none beyond
  /// max_action_norm. Set when the pipeline's contacts are affordance candidates and
  /// `affordance.enforce_action_sets` is true; the safety filter projects every contact's
  /// displacement onto its set (a controller may plan within it, e.g. mpc's half-planes).
  std::vector<ActionSet> action_sets;
};

/// Everything a controller may use in one step. Sizes: d dimension, e markers, l contacts,
/// o feature components.
struct ControlInput {
  int step = 0;       ///< 0-based control step
  double time = 0.0;  ///< s since start
  double dt = 0.0;    ///< control period, s
  int dimension = 2;
  int contact_count = 0;

  Vector markers;                  ///< measured marker positions s (d*e, m); an invalid
                                   ///< marker holds its last valid value
  std::vector<bool> marker_valid;  ///< e entries; false: not seen in this frame
  Vector kappa;                    ///< features from the measured markers (o)
  Vector kappa_target;             ///< kappa* (o)
  Vector weights;                  ///< diagonal of Q (o)
  Matrix dkappa_ds;                ///< o x (d*e) at the measured markers
  double loss = 0.0;               ///< 1/2 (kappa - kappa*)^T Q (kappa - kappa*)
  Vector contact_positions;        ///< current tool positions (d*l, m)
  Vector previous_action;          ///< the action applied in the last step (d*l, m)
  ControlLimits limits;

  /// The pipeline's model, query-only (see above); null for model-free controllers.
  ModelQuery* model = nullptr;
  /// The pipeline's features at any marker vector (kappa(s), dkappa/ds(s)), e.g. at predicted
  /// markers; at input.markers they equal kappa and dkappa_ds. Set by the core in every run;
  /// valid during computeAction() only.
  const FeatureFunction* features = nullptr;

  /// dL/ds = (kappa - kappa*)^T Q dkappa/ds, as a column vector (d*e).
  Vector lossGradientMarkers() const;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// True if the controller needs ControlInput::model (the pipeline must then have one).
  virtual bool requiresModel() const = 0;
  /// Called once before the first step, and again if the run restarts.
  virtual void reset(int dimension, int contact_count, int marker_count) {
    (void)dimension, (void)contact_count, (void)marker_count;
  }
  /// This step's displacement of each contact (d*l, m). Throws RuntimeFault when it cannot
  /// produce one (e.g. its solver failed); the run then stops all actuators.
  virtual Vector computeAction(const ControlInput& input) = 0;
  /// A one-line status of the last step (solver iterations, ...), written to the run's
  /// controller_status.csv when non-empty (README, outputs); may be empty.
  virtual std::string lastStatus() const { return {}; }

  /// The features the controller predicts for the next measurement, kappa_{k+1} (o entries,
  /// ControlInput::kappa's units), valid after computeAction(); empty when it makes no
  /// prediction. The core logs tracking_error = |kappa measured at k+1 - kappa predicted at k|
  /// (Euclidean norm) per step in log.csv and its mean in summary.json (tracking_error_mean):
  /// the paper's feature tracking error (Fig. 14b).
  virtual Vector predictedFeatures() const { return {}; }

  /// Names of the figures lastMetrics() reports each step (e.g. "solve_ms", "evaluations",
  /// "budget_hit"), fixed once reset() has run. The core writes one log.csv column per name,
  /// `controller.NAME`, and in summary.json `controller_metrics: {NAME: {mean, max, sum}}`.
  virtual std::vector<std::string> metricNames() const { return {}; }
  /// The last step's value of every metricNames() entry, in that order (NaN: not measured
  /// this step, skipped in the summary's statistics).
  virtual std::vector<double> lastMetrics() const { return {}; }
};

}  // namespace softafford
