// FeatureStack: the pipeline's features, stacked into one kappa (paper eqs. 5 and 7).
//
// Features are added already configured (FeatureDescriptor::configure), in `features:` order.
// Feature i occupies components [offset(i), offset(i) + size_i) of kappa; every Jacobian has
// d*e columns (all pipeline markers), so the stacked dkappa/ds is the features' rows stacked.
//
// Loss (eq. 7): L = 1/2 (kappa - kappa*)^T Q (kappa - kappa*), Q = diag(weights()).
// Gradient: dL/ds = dkappa/ds^T Q (kappa - kappa*) (a column, d*e).
//
// Errors: a feature that returns a wrong-sized or non-finite result makes the stack throw
// RuntimeFault naming the feature (`f1_angle`); features' own RuntimeFaults pass through.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "softafford/feature_descriptor.hpp"
#include "softafford/feature_function.hpp"
#include "softafford/types.hpp"

namespace softafford::core {

class FeatureStack final : public FeatureFunction {
 public:
  /// Appends a configured feature; `name` (usually its plugin name) labels its components.
  /// Throws RuntimeFault if its componentNames() or weights() do not have size() entries or a
  /// weight is negative or non-finite.
  void add(std::shared_ptr<FeatureDescriptor> feature, std::string name);

  int featureCount() const { return static_cast<int>(entries_.size()); }
  const FeatureDescriptor& feature(int i) const { return *entries_.at(i).feature; }
  /// "f<i>_<name>", the prefix of feature i's component names.
  std::string label(int i) const;
  /// First component of feature i in kappa.
  int offset(int i) const { return entries_.at(i).offset; }

  /// Total number of components o.
  int size() const override { return size_; }
  /// "f<i>_<name>.<component>" for every component, e.g. "f0_distance.distance".
  std::vector<std::string> componentNames() const;

  /// kappa (o) from the marker positions s (d*e).
  Vector value(const Vector& s) const override;
  /// dkappa/ds, o x (d*e).
  Matrix jacobian(const Vector& s) const override;
  /// Gives every feature the reference marker positions s0 (d*e, m), the markers the run
  /// starts from (FeatureDescriptor::setReference). Call it before value() and jacobian():
  /// some features measure from the reference (distance with line_deviation). target(s0)
  /// and targetMarkerPositions(s0, ...) call it.
  void setReference(const Vector& s0);
  /// kappa* (o) for the reference s0: setReference(s0), then every feature's target().
  Vector target(const Vector& s0);
  /// Diagonal of Q (o).
  Vector weights() const { return weights_; }

  /// L = 1/2 (kappa - kappa*)^T Q (kappa - kappa*).
  double loss(const Vector& kappa, const Vector& kappa_target) const;
  /// dL/dkappa = Q (kappa - kappa*) (o).
  Vector lossGradientFeatures(const Vector& kappa, const Vector& kappa_target) const;
  /// dL/ds = dkappa_ds^T Q (kappa - kappa*) (d*e), with dkappa_ds from jacobian().
  Vector lossGradient(const Vector& kappa, const Vector& kappa_target,
                      const Matrix& dkappa_ds) const;
  /// The same, evaluating value() and jacobian() at s.
  Vector lossGradient(const Vector& s, const Vector& kappa_target) const;

  /// Target marker positions, for the reference s0 (setReference(s0) first), from every
  /// feature that defines them. `positions` (d*e) should hold s0 (markers no feature targets
  /// keep their entries); `used` gets e entries, true for targeted markers. Returns false if
  /// no feature defines targets (`used` all false, or empty when no feature reported e). Two
  /// features giving one marker different targets (by more than 1e-12 m) throw RuntimeFault.
  bool targetMarkerPositions(const Vector& s0, Vector& positions, std::vector<bool>& used);

 private:
  struct Entry {
    std::shared_ptr<FeatureDescriptor> feature;
    std::string name;
    int offset = 0;
    int size = 0;
  };
  void checkResult(int i, const Vector& result, const char* what) const;

  std::vector<Entry> entries_;
  int size_ = 0;
  Vector weights_;
};

}  // namespace softafford::core
