// FunctionFeatures: the SDK's FeatureFunction (feature_function.hpp: kappa = f(s) and
// dkappa/ds at any marker vector, as the MPC needs them at PREDICTED markers) made from two
// callables, for the library's tests and benchmarks. In a run the controller gets the
// pipeline's features as ControlInput::features.
//
// s is the full stacked marker vector (d*e, m, node-major as in types.hpp); kappa has o
// components (units of the features: m for distances, 1 for cosines); dkappa/ds is o x (d*e).
#pragma once

#include <functional>
#include <utility>

#include "softafford/feature_function.hpp"

namespace softafford::mpc {

class FunctionFeatures : public FeatureFunction {
 public:
  using ValueFn = std::function<Vector(const Vector&)>;
  using JacobianFn = std::function<Matrix(const Vector&)>;
  FunctionFeatures(int size, ValueFn value, JacobianFn jacobian)
      : size_(size), value_(std::move(value)), jacobian_(std::move(jacobian)) {}
  int size() const override { return size_; }
  Vector value(const Vector& s) const override { return value_(s); }
  Matrix jacobian(const Vector& s) const override { return jacobian_(s); }

 private:
  int size_;
  ValueFn value_;
  JacobianFn jacobian_;
};

}  // namespace softafford::mpc
