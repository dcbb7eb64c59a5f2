#include "stop_criteria.hpp"

namespace softafford::core {

StopCriteria::StopCriteria(const Value& stop, int feature_size) {
  if (stop.has("loss_below")) loss_below_ = stop.getReal("loss_below");
  if (stop.has("loss_reduction")) loss_reduction_ = stop.getReal("loss_reduction");
  if (stop.has("feature_error_below")) {
    Vector bounds = stop.getVector("feature_error_below");
    if (bounds.size() == 1) bounds = Vector::Constant(feature_size, bounds[0]);
    if (bounds.size() != feature_size) {
      const std::string expected =
          feature_size == 1 ? "expected 1 bound (the feature has 1 component)"
                            : "expected 1 bound (for every component) or " +
                                  std::to_string(feature_size) + " (one per feature component)";
      throw stop.errorAt("feature_error_below", expected + ", got " + std::to_string(bounds.size()),
                         "pipeline");
    }
    feature_error_below_ = bounds;
  }
  hold_steps_ = static_cast<int>(stop.getInt("hold_steps"));
  fixed_duration_ = stop.has("fixed_duration") && stop.getBool("fixed_duration");
}

std::optional<std::string> StopCriteria::check(const Vector& kappa, const Vector& target,
                                               double loss, double initial_loss) {
  std::optional<std::string> met;
  if (loss_below_ && loss < *loss_below_) met = "loss_below";
  if (!met && feature_error_below_ &&
      ((kappa - target).cwiseAbs().array() < feature_error_below_->array()).all())
    met = "feature_error_below";
  if (!met && loss_reduction_ && initial_loss > 0 && loss < *loss_reduction_ * initial_loss)
    met = "loss_reduction";
  held_ = met ? held_ + 1 : 0;
  if (met && held_ >= hold_steps_) return met;
  return std::nullopt;
}

}  // namespace softafford::core
