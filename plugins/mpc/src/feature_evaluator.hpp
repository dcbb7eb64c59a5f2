// FeatureEvaluator: the task features kappa = f_c(s) and dkappa/ds at any marker vector s
// (paper eq. 5), as the MPC needs them at PREDICTED markers, not only at the measured ones.
//
// s is the full stacked marker vector (d*e, m, node-major as in types.hpp); kappa has o
// components (units of the features: m for distances, 1 for cosines); dkappa/ds is o x (d*e).
// The core's FeatureStack (value(s), jacobian(s)) plugs in through FunctionFeatures.
#pragma once

#include <functional>
#include <utility>

#include "softafford/types.hpp"

namespace softafford::mpc {

class FeatureEvaluator {
 public:
  virtual ~FeatureEvaluator() = default;
  /// Number of components o.
  virtual int size() const = 0;
  /// kappa (o) and dkappa/ds (o x (d*e)) at s (d*e).
  virtual void evaluate(const Vector& s, Vector& kappa, Matrix& dkappa_ds) const = 0;
};

/// A FeatureEvaluator from two callables (e.g. a FeatureStack's value and jacobian).
class FunctionFeatures : public FeatureEvaluator {
 public:
  using ValueFn = std::function<Vector(const Vector&)>;
  using JacobianFn = std::function<Matrix(const Vector&)>;
  FunctionFeatures(int size, ValueFn value, JacobianFn jacobian)
      : size_(size), value_(std::move(value)), jacobian_(std::move(jacobian)) {}
  int size() const override { return size_; }
  void evaluate(const Vector& s, Vector& kappa, Matrix& dkappa_ds) const override {
    kappa = value_(s);
    dkappa_ds = jacobian_(s);
  }

 private:
  int size_;
  ValueFn value_;
  JacobianFn jacobian_;
};

}  // namespace softafford::mpc
