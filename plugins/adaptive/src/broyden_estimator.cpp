#include "broyden_estimator.hpp"

#include <stdexcept>
#include <string>

namespace softafford::adaptive {

void BroydenEstimator::reset(int marker_coordinates, int action_size) {
  jacobian_ =
      settings_.initial_identity
          ? Matrix(settings_.initial_value * Matrix::Identity(marker_coordinates, action_size))
          : Matrix::Constant(marker_coordinates, action_size, settings_.initial_value);
}

bool BroydenEstimator::update(const Vector& ds, const Vector& a) {
  if (ds.size() != jacobian_.rows() || a.size() != jacobian_.cols())
    throw std::invalid_argument(
        "adaptive: update with ds of " + std::to_string(ds.size()) + " and a of " +
        std::to_string(a.size()) + " entries for a Jacobian estimate of " +
        std::to_string(jacobian_.rows()) + " x " + std::to_string(jacobian_.cols()));
  if (!ds.allFinite() || !a.allFinite())
    throw std::invalid_argument("adaptive: non-finite marker motion or action");
  const double a2 = a.squaredNorm();
  if (a2 <= settings_.min_action_norm * settings_.min_action_norm) return false;
  const Vector r = ds - jacobian_ * a;
  const double g = settings_.normalized ? settings_.gain / a2 : settings_.gain;
  jacobian_.noalias() += g * r * a.transpose();
  return true;
}

}  // namespace softafford::adaptive
