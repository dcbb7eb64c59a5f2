#include "adaptive_baseline.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace softafford::adaptive {

Vector adaptiveAction(const Matrix& J_hat, const Vector& dL_ds, double gain, double max_norm,
                      int dimension, int* clipped) {
  if (dL_ds.size() != J_hat.rows())
    throw std::invalid_argument("adaptive: dL/ds has " + std::to_string(dL_ds.size()) +
                                " entries, the Jacobian estimate " + std::to_string(J_hat.rows()) +
                                " rows");
  Vector a = -gain * (J_hat.transpose() * dL_ds);
  if (clipped) *clipped = 0;
  for (Index c = 0; c + dimension <= a.size(); c += dimension) {
    auto block = a.segment(c, dimension);
    const double norm = block.norm();
    if (norm > max_norm) {
      block *= max_norm / norm;
      if (clipped) ++*clipped;
    }
  }
  return a;
}

AdaptiveBaseline::AdaptiveBaseline(AdaptiveSettings settings)
    : settings_(settings), estimator_(settings.estimator) {
  if (!(settings.max_action_norm > 0.0) || !std::isfinite(settings.gain))
    throw std::invalid_argument("adaptive: max_action_norm must be > 0 and gain finite");
  if (!(settings.probe_size >= 0.0) || !std::isfinite(settings.probe_size))
    throw std::invalid_argument("adaptive: probe_size must be >= 0 and finite");
}

void AdaptiveBaseline::setMaxActionNorm(double bound) {
  if (!(bound > 0.0)) throw std::invalid_argument("adaptive: max_action_norm must be > 0");
  settings_.max_action_norm = bound;
}

void AdaptiveBaseline::reset(int dimension, int contact_count, int marker_count) {
  dimension_ = dimension;
  action_size_ = dimension * contact_count;
  if (settings_.probe)
    estimator_.reset(Matrix::Zero(dimension * marker_count, action_size_));
  else
    estimator_.reset(dimension * marker_count, static_cast<int>(action_size_));
  has_previous_ = false;
  updates_ = 0;
  probe_step_ = 0;
}

double AdaptiveBaseline::probeSize() const {
  const double size = settings_.probe_size > 0.0 ? settings_.probe_size : settings_.max_action_norm;
  if (!std::isfinite(size))
    throw std::invalid_argument("adaptive: probing needs a probe size or a finite action bound");
  return size;
}

Vector AdaptiveBaseline::probeStep(const Vector& ds, bool has_ds) {
  const double size = probeSize();
  if (probe_step_ > 0 && has_ds) {
    const Index coordinate = (probe_step_ - 1) / 2;
    if ((probe_step_ - 1) % 2 == 0) {
      probe_plus_ = ds;  // the response to +size
    } else {
      Matrix J = estimator_.jacobian();
      J.col(coordinate) = (probe_plus_ - ds) / (2.0 * size);
      estimator_.reset(J);
      ++updates_;
    }
  }
  Vector a = Vector::Zero(action_size_);
  if (probe_step_ < 2 * action_size_) a(probe_step_ / 2) = probe_step_ % 2 == 0 ? size : -size;
  ++probe_step_;
  return a;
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
  const bool has_motion = has_previous_ && previous_action.size() == J.cols();
  const Vector ds = has_motion ? Vector(markers - previous_markers_) : Vector();
  if (probe_step_ < probeSteps() || (settings_.probe && probe_step_ == probeSteps())) {
    // Probing, or the step that records the response to the last probe.
    const int updates_before = updates_;
    const Vector probe = probeStep(ds, has_motion);
    out.updated = updates_ > updates_before;
    out.probing = probe_step_ <= probeSteps();
    if (out.probing) {
      out.action = probe;
      out.predicted_kappa = kappa + dkappa_ds * (estimator_.jacobian() * out.action);
      previous_markers_ = markers;
      has_previous_ = true;
      return out;
    }
  } else if (has_motion) {
    out.residual = (ds - J * previous_action).norm();
    out.updated = estimator_.update(ds, previous_action);
    if (out.updated) ++updates_;
    if (!out.updated) out.residual = std::numeric_limits<double>::quiet_NaN();
  }
  out.action = adaptiveAction(estimator_.jacobian(), dL_ds, settings_.gain,
                              settings_.max_action_norm, dimension_, &out.clipped);
  out.predicted_kappa = kappa + dkappa_ds * (estimator_.jacobian() * out.action);
  previous_markers_ = markers;
  has_previous_ = true;
  return out;
}

}  // namespace softafford::adaptive
