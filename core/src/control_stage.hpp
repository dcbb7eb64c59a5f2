// The run loop's control stage: this step's ControlInput, built from what the other stages
// hold, handed to the controller.
#pragma once

#include <string>
#include <vector>

#include "feature_stage.hpp"
#include "softafford/controller.hpp"
#include "softafford/deformation_model.hpp"

namespace softafford::core {

/// What the controller is shown of one step (references into the other stages' state).
struct ControlObservation {
  int step = 0;
  double time = 0.0;                      ///< s
  const Vector& markers;                  ///< held marker positions (d*e, m)
  const std::vector<bool>& marker_valid;  ///< e
  const FeatureValues& features;          ///< kappa, dkappa/ds, loss at the markers
  const Vector& kappa_target;             ///< o
  const Vector& weights;                  ///< diagonal of Q (o)
  const Vector& contact_positions;        ///< current tool positions (d*l, m)
};

class ControlStage {
 public:
  /// Resets the controller for `dimension`, `contacts` and `markers`. `model` (may be null)
  /// is given to the controller only if it requiresModel(); `features` always
  /// (ControlInput::features). Owns none of them.
  ControlStage(Controller& controller, DeformationModel* model, const FeatureFunction& features,
               const ControlLimits& limits, double dt, int dimension, int contacts, int markers);
  /// The controller's action (d*l, m), unfiltered. The controller's RuntimeFault passes.
  Vector compute(const ControlObservation& observed);
  /// The action the actuators took: the next step's ControlInput::previous_action.
  void applied(const Vector& action) { previous_action_ = action; }
  /// The controller's status of its last step (Controller::lastStatus()); may be empty.
  std::string status() const { return controller_.lastStatus(); }

 private:
  Controller& controller_;
  DeformationModel* model_;
  const FeatureFunction& features_;
  ControlLimits limits_;
  double dt_;
  int dimension_, contacts_;
  Vector previous_action_;
};

}  // namespace softafford::core
