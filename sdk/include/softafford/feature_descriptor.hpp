// FeatureDescriptor: a task feature kappa = f_c(s) of the marker positions (paper eq. 5).
//
// The pipeline lists its markers once (top-level `markers:`); a feature uses some of them,
// by their position in that list. s is always the full stacked vector of all pipeline
// markers (d*e, m), so Jacobians of stacked features line up.
//
// Call order (the core's FeatureStack keeps it): configure() once; setReference(s0) with the
// initial markers before any other call, and again whenever the reference changes; then
// value(), jacobian(), target(), ... in any order. setReference() is the only call after
// configure() that may change a feature: everything else is const and a pure function of
// the parameters, the reference and its argument.
#pragma once

#include <string>
#include <vector>

#include "softafford/types.hpp"

namespace softafford {

class FeatureDescriptor {
 public:
  virtual ~FeatureDescriptor() = default;

  /// Called once before use with the pipeline's dimension d and marker count e. Throws
  /// ConfigError (anchored at the feature's YAML, e.g. its `markers:` key) when the feature
  /// cannot work with them: wrong number of markers, index out of range, d unsupported.
  virtual void configure(int dimension, int marker_count) = 0;

  /// Number of components o of kappa.
  virtual int size() const = 0;
  /// One short name per component, for the log's columns ("distance", "dev1", "x0"...).
  virtual std::vector<std::string> componentNames() const = 0;

  /// Sets the reference marker positions s0 (d*e, m): the markers the run starts from.
  /// A feature whose target or value is relative to the start (a multiple of the initial
  /// distance, offsets from the initial positions, the line through the initial markers)
  /// derives and keeps it here. Throws RuntimeFault when s0 is degenerate for the feature
  /// (e.g. coincident markers), ConfigError when a target it implies is out of range.
  virtual void setReference(const Vector& reference_markers) = 0;

  /// kappa (size o) from all marker positions s (d*e).
  virtual Vector value(const Vector& s) const = 0;
  /// d kappa / d s, o x (d*e). Columns of unused markers are zero.
  virtual Matrix jacobian(const Vector& s) const = 0;
  /// kappa* (size o), from the parameters and the reference of setReference().
  virtual Vector target() const = 0;
  /// Diagonal of Q (size o), >= 0: the loss is 1/2 (kappa - kappa*)^T Q (kappa - kappa*).
  virtual Vector weights() const = 0;

  /// Target marker positions (d*e) where the feature defines them (multi-point), for
  /// `marker_rmse_m`; false otherwise. `positions` holds d*e coordinates on entry (the
  /// caller's, usually the reference): the feature overwrites those of the markers it
  /// targets and sets `used` (e entries) true for them, false for the others.
  virtual bool targetMarkerPositions(Vector& positions, std::vector<bool>& used) const {
    (void)positions, (void)used;
    return false;
  }
};

}  // namespace softafford
