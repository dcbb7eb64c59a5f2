#include "feature_stage.hpp"

#include <cmath>

namespace softafford::core {

std::optional<double> LatchedTargets::markerRmse(const Vector& s, int dimension) const {
  const int d = dimension;
  double sum = 0.0;
  int used_count = 0;
  for (int i = 0; i < static_cast<int>(s.size()) / d; ++i) {
    if (i < static_cast<int>(used.size()) && !used[i]) continue;
    sum += (s.segment(d * i, d) - markers.segment(d * i, d)).squaredNorm();
    ++used_count;
  }
  return used_count > 0 ? std::optional<double>(std::sqrt(sum / used_count)) : std::nullopt;
}

const LatchedTargets& FeatureStage::latch(const Vector& s0) {
  targets_.kappa = features_.target(s0);
  targets_.markers = s0;
  targets_.has_markers = features_.targetMarkerPositions(s0, targets_.markers, targets_.used);
  return targets_;
}

const FeatureValues& FeatureStage::evaluate(const Vector& s) {
  values_.kappa = features_.value(s);
  values_.dkappa_ds = features_.jacobian(s);
  values_.loss = features_.loss(values_.kappa, targets_.kappa);
  return values_;
}

}  // namespace softafford::core
