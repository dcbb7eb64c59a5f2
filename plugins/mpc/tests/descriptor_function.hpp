// The core's FeatureStack for one feature, as the mpc tests hand it to the controller:
// kappa(s), dkappa/ds(s) (ControlInput::features).
#pragma once

#include "softafford/feature_descriptor.hpp"
#include "softafford/feature_function.hpp"

namespace softafford::mpc {

class DescriptorFunction : public FeatureFunction {
 public:
  explicit DescriptorFunction(const FeatureDescriptor& f) : f_(f) {}
  int size() const override { return f_.size(); }
  Vector value(const Vector& s) const override { return f_.value(s); }
  Matrix jacobian(const Vector& s) const override { return f_.jacobian(s); }

 private:
  const FeatureDescriptor& f_;
};

}  // namespace softafford::mpc
