// Out-of-line parts of the interface classes.
#include "softafford/config_error.hpp"
#include "softafford/controller.hpp"
#include "softafford/deformation_model.hpp"

namespace softafford {

const char* jacobianModeName(JacobianMode mode) {
  return mode == JacobianMode::Step ? "step" : "static";
}

std::string DeformationModel::convergeForwardSolves(double) {
  return {};
}

SolveReport DeformationModel::contactJacobians(JacobianMode, Matrix&, Matrix&) {
  throw RuntimeFault("this deformation model does not provide contact stiffness Jacobians");
}

void DeformationModel::setMarkers(std::vector<EmbeddedPoint> markers) {
  markers_ = std::move(markers);
  marker_matrix_ = embeddingMatrix(markers_, dimension(), nodeCount());
}

Vector ControlInput::lossGradientMarkers() const {
  const Vector weighted_error = weights.cwiseProduct(kappa - kappa_target);
  return dkappa_ds.transpose() * weighted_error;
}

}  // namespace softafford
