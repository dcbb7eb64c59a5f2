#include "safety_filter.hpp"

#include <cstdio>

namespace softafford::core {

SafetyFilter::SafetyFilter(int dimension, int contacts, double max_norm)
    : dimension_(dimension), contacts_(contacts), max_norm_(max_norm) {}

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
