#include "control_stage.hpp"

namespace softafford::core {

ControlStage::ControlStage(Controller& controller, DeformationModel* model,
                           const FeatureFunction& features, const ControlLimits& limits, double dt,
                           int dimension, int contacts, int markers)
    : controller_(controller),
      model_(model),
      features_(features),
      limits_(limits),
      dt_(dt),
      dimension_(dimension),
      contacts_(contacts),
      previous_action_(Vector::Zero(dimension * contacts)) {
  controller_.reset(dimension, contacts, markers);
}

Vector ControlStage::compute(const ControlObservation& observed) {
  ControlInput input;
  input.step = observed.step;
  input.time = observed.time;
  input.dt = dt_;
  input.dimension = dimension_;
  input.contact_count = contacts_;
  input.markers = observed.markers;
  input.marker_valid = observed.marker_valid;
  input.kappa = observed.features.kappa;
  input.kappa_target = observed.kappa_target;
  input.weights = observed.weights;
  input.dkappa_ds = observed.features.dkappa_ds;
  input.loss = observed.features.loss;
  input.contact_positions = observed.contact_positions;
  input.previous_action = previous_action_;
  input.limits = limits_;
  input.model = controller_.requiresModel() ? model_ : nullptr;
  input.features = &features_;
  return controller_.computeAction(input);
}

}  // namespace softafford::core
