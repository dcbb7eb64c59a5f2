#include "adaptive_baseline.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace softafford::adaptive {

Vector adaptiveAction(const Matrix& J_hat, const Vector& dL_ds, double gain, double max_norm,
                      int dimension) {
  if (dL_ds.size() != J_hat.rows())
    throw std::invalid_argument("adaptive: dL/ds has " + std::to_string(dL_ds.size()) +
                                " entries, the Jacobian estimate " + std::to_string(J_hat.rows()) +
                                " rows");
  Vector a = -gain * (J_hat.transpose() * dL_ds);
  for (Index c = 0; c + dimension <= a.size(); c += dimension) {
    auto block = a.segment(c, dimension);
    const double norm = block.norm();
    if (norm > max_norm) block *= max_norm / norm;
  }
  return a;
}

AdaptiveBaseline::AdaptiveBaseline(AdaptiveSettings settings)
    : settings_(settings), estimator_(settings.estimator) {
  if (!(settings.max_action_norm > 0.0) || !std::isfinite(settings.gain))
    throw std::invalid_argument("adaptive: max_action_norm must be > 0 and gain finite");
}

void AdaptiveBaseline::reset(int dimension, int contact_count, int marker_count) {
  dimension_ = dimension;
  estimator_.reset(dimension * marker_count, dimension * contact_count);
  has_previous_ = false;
  updates_ = 0;
}

AdaptiveBaseline::Step AdaptiveBaseline::step(const Vector& markers, const Vector& previous_action,
                                              const Vector& kappa, const Matrix& dkappa_ds,
                                              const Vector& dL_ds) {
  const Matrix& J = estimator_.jacobian();
  if (markers.size() != J.rows() || dkappa_ds.rows() != kappa.size() ||
      dkappa_ds.cols() != J.rows())
    throw std::invalid_argument("adaptive: markers, kappa or dkappa/ds do not match the " +
                                std::to_string(J.rows()) + " marker coordinates");
  Step out;
  if (has_previous_ && previous_action.size() == J.cols()) {
    out.updated = estimator_.update(markers - previous_markers_, previous_action);
    if (out.updated) ++updates_;
  }
  out.action = adaptiveAction(estimator_.jacobian(), dL_ds, settings_.gain,
                              settings_.max_action_norm, dimension_);
  out.predicted_kappa = kappa + dkappa_ds * (estimator_.jacobian() * out.action);
  previous_markers_ = markers;
  has_previous_ = true;
  return out;
}

}  // namespace softafford::adaptive
