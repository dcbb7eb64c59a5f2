// FeatureDescriptor: a task feature kappa = f_c(s) of the marker positions (paper eq. 5).
//
// The pipeline lists its markers once (top-level `markers:`); a feature uses some of them,
// by their position in that list. s is always the full stacked vector of all pipeline
// markers (d*e, m), so Jacobians of stacked features line up.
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

  /// kappa (size o) from all marker positions s (d*e).
  virtual Vector value(const Vector& s) const = 0;
  /// d kappa / d s, o x (d*e). Columns of unused markers are zero.
  virtual Matrix jacobian(const Vector& s) const = 0;
  /// kappa* (size o), resolved once from the initial marker positions s0.
  virtual Vector target(const Vector& s0) const = 0;
  /// Diagonal of Q (size o), >= 0: the loss is 1/2 (kappa - kappa*)^T Q (kappa - kappa*).
  virtual Vector weights() const = 0;

  /// Target marker positions (d*e) where the feature defines them (multi-point), for
  /// `marker_rmse_m`; false otherwise. Markers the feature does not use are left alone; their
  /// entries of `used` are set false.
  virtual bool targetMarkerPositions(const Vector& s0, Vector& positions,
                                     std::vector<bool>& used) const {
    (void)s0, (void)positions, (void)used;
    return false;
  }
};

}  // namespace softafford
