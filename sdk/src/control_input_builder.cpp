#include "softafford/testing/control_input_builder.hpp"

#include <stdexcept>
#include <string>

#include "softafford/deformation_model.hpp"
#include "softafford/feature_descriptor.hpp"

#include "control_input_features.hpp"

namespace softafford::testing {
namespace {

void expectSize(const char* what, Index size, Index expected, const std::string& why) {
  if (size != expected)
    throw std::invalid_argument(std::string("ControlInputBuilder: ") + what + " has " +
                                std::to_string(size) + " entries, expected " +
                                std::to_string(expected) + " (" + why + ")");
}

/// The model's contact nodes' current positions (d*l, m).
Vector contactPositionsOf(const DeformationModel& model) {
  const int d = model.dimension();
  Vector positions(d * model.contactCount());
  for (int c = 0; c < model.contactCount(); ++c)
    positions.segment(d * c, d) = model.positions().segment(d * model.contactNodes()[c], d);
  return positions;
}

}  // namespace

ControlInputBuilder::ControlInputBuilder(int dimension, int contact_count) {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("ControlInputBuilder: dimension must be 2 or 3, got " +
                                std::to_string(dimension));
  if (contact_count < 0) throw std::invalid_argument("ControlInputBuilder: negative contact count");
  input_.dimension = dimension;
  input_.contact_count = contact_count;
  input_.dt = 0.01;
}

ControlInputBuilder& ControlInputBuilder::step(int step, double dt) {
  input_.step = step;
  input_.dt = dt;
  input_.time = step * dt;
  return *this;
}

ControlInputBuilder& ControlInputBuilder::markers(const Vector& s) {
  markers_ = s;
  return *this;
}

ControlInputBuilder& ControlInputBuilder::markerValid(std::vector<bool> valid) {
  marker_valid_ = std::move(valid);
  return *this;
}

ControlInputBuilder& ControlInputBuilder::reference(const Vector& s0) {
  reference_ = s0;
  return *this;
}

ControlInputBuilder& ControlInputBuilder::features(const Vector& kappa, const Vector& kappa_target,
                                                   const Vector& weights, const Matrix& dkappa_ds) {
  if (!features_.empty())
    throw std::invalid_argument("ControlInputBuilder: features() after feature()");
  direct_features_ = true;
  input_.kappa = kappa;
  input_.kappa_target = kappa_target;
  input_.weights = weights;
  input_.dkappa_ds = dkappa_ds;
  return *this;
}

ControlInputBuilder& ControlInputBuilder::feature(FeatureDescriptor& feature) {
  if (direct_features_)
    throw std::invalid_argument("ControlInputBuilder: feature() after features()");
  features_.push_back(&feature);
  return *this;
}

ControlInputBuilder& ControlInputBuilder::model(DeformationModel& model) {
  model_ = &model;
  return *this;
}

ControlInputBuilder& ControlInputBuilder::contactPositions(const Vector& positions) {
  contact_positions_ = positions;
  return *this;
}

ControlInputBuilder& ControlInputBuilder::previousAction(const Vector& action) {
  previous_action_ = action;
  return *this;
}

ControlInputBuilder& ControlInputBuilder::limits(const ControlLimits& limits) {
  input_.limits = limits;
  return *this;
}

ControlInputBuilder& ControlInputBuilder::maxActionNorm(double norm) {
  input_.limits.max_action_norm = norm;
  return *this;
}

ControlInput ControlInputBuilder::build() const {
  ControlInput input = input_;
  const int d = input.dimension, l = input.contact_count;
  if (model_ && model_->dimension() != d)
    throw std::invalid_argument("ControlInputBuilder: the model is " +
                                std::to_string(model_->dimension()) + "D, the input " +
                                std::to_string(d) + "D");
  if (markers_) {
    input.markers = *markers_;
  } else if (model_) {
    input.markers = model_->markerPositions();
  } else {
    throw std::invalid_argument("ControlInputBuilder: no markers() and no model()");
  }
  if (input.markers.size() % d != 0)
    throw std::invalid_argument("ControlInputBuilder: markers has " +
                                std::to_string(input.markers.size()) +
                                " entries, not a multiple of d = " + std::to_string(d));
  const Index e = input.markers.size() / d;
  if (model_)
    expectSize("markers", input.markers.size(), d * model_->markerCount(),
               "d * the model's markers");
  input.marker_valid = marker_valid_ ? *marker_valid_ : std::vector<bool>(e, true);
  expectSize("markerValid", static_cast<Index>(input.marker_valid.size()), e, "one per marker");

  if (!features_.empty()) {
    const Vector s0 = reference_ ? *reference_ : input.markers;
    expectSize("reference", s0.size(), d * e, "d * markers");
    Index o = 0;
    for (const FeatureDescriptor* f : features_) o += f->size();
    input.kappa.resize(o);
    input.kappa_target.resize(o);
    input.weights.resize(o);
    input.dkappa_ds.resize(o, d * e);
    Index row = 0;
    for (FeatureDescriptor* f : features_) {
      const Index size = f->size();
      // The reference first: some features measure from s0 (distance's line_deviation).
      f->setReference(s0);
      input.kappa_target.segment(row, size) = f->target();
      input.kappa.segment(row, size) = f->value(input.markers);
      input.weights.segment(row, size) = f->weights();
      input.dkappa_ds.middleRows(row, size) = f->jacobian(input.markers);
      row += size;
    }
  }
  const Index o = input.kappa.size();
  expectSize("kappa_target", input.kappa_target.size(), o, "one per feature component");
  expectSize("weights", input.weights.size(), o, "one per feature component");
  expectSize("dkappa_ds rows", input.dkappa_ds.rows(), o, "one per feature component");
  if (o > 0) expectSize("dkappa_ds columns", input.dkappa_ds.cols(), d * e, "d * markers");
  input.features = features_.empty()
                       ? &detail::linearFeatures(input.kappa, input.dkappa_ds, input.markers)
                       : &detail::stackedFeatures(features_);
  const Vector error = input.kappa - input.kappa_target;
  input.loss = 0.5 * error.dot(input.weights.cwiseProduct(error));

  if (contact_positions_) {
    input.contact_positions = *contact_positions_;
  } else if (model_ && model_->contactCount() == l) {
    input.contact_positions = contactPositionsOf(*model_);
  } else {
    input.contact_positions = Vector::Zero(d * l);
  }
  expectSize("contactPositions", input.contact_positions.size(), d * l, "d * contacts");
  input.previous_action = previous_action_ ? *previous_action_ : Vector::Zero(d * l);
  expectSize("previousAction", input.previous_action.size(), d * l, "d * contacts");
  if (model_) {
    expectSize("the model's contacts", model_->contactCount(), l, "contacts of the input");
    input.model = model_;
  }
  return input;
}

}  // namespace softafford::testing
