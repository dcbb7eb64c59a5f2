#include "safety_filter.hpp"

#include <cstdio>

#include "action_set_projection.hpp"

namespace softafford::core {

SafetyFilter::SafetyFilter(int dimension, int contacts, double max_norm,
                           std::vector<ActionSet> action_sets)
    : dimension_(dimension),
      contacts_(contacts),
      max_norm_(max_norm),
      action_sets_(std::move(action_sets)) {}

SafetyVerdict SafetyFilter::apply(Vector& action) const {
  SafetyVerdict verdict;
  if (action.size() != dimension_ * contacts_) {
    verdict.ok = false;
    verdict.fault = "controller returned an action of size " + std::to_string(action.size()) +
                    ", expected " + std::to_string(dimension_ * contacts_);
    return verdict;
  }
  if (!action.allFinite()) {
    verdict.ok = false;
    verdict.fault = "controller returned a non-finite action (NaN or Inf)";
    action.setZero();
    return verdict;
  }
  for (int c = 0; c < contacts_; ++c) {
    auto displacement = action.segment(dimension_ * c, dimension_);
    if (static_cast<std::size_t>(c) < action_sets_.size()) {
      const Vector projected = projectOntoActionSet(action_sets_[c], displacement);
      if ((projected - displacement).norm() > kCountTolerance * max_norm_)
        ++verdict.clamped_contacts;
      displacement = projected;
    }
    const double norm = displacement.norm();
    if (norm > max_norm_) {
      displacement *= max_norm_ / norm;
      if (norm > max_norm_ * (1.0 + kCountTolerance)) ++verdict.clamped_contacts;
    }
  }
  return verdict;
}

SafetyVerdict SafetyFilter::checkSensorAge(double now, double frame_time, double timeout) {
  SafetyVerdict verdict;
  if (now - frame_time > timeout) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "sensor data is stale: newest frame is %.3f s old (timeout %.3f s)",
                  now - frame_time, timeout);
    verdict.ok = false;
    verdict.fault = text;
  }
  return verdict;
}

}  // namespace softafford::core
