// FeatureFunction: the pipeline's task features kappa = f(s) and dkappa/ds at ANY marker
// vector s, not only at the measured one (paper eq. 5). A predictive controller (mpc)
// evaluates its cost at predicted markers through it (ControlInput::features).
//
// s is the stacked marker vector (d*e, m, node-major as in types.hpp, the pipeline's
// `markers:` order); kappa has o components in the features' units (m for distances, 1 for
// cosines), stacked in the pipeline's `features:` order, as ControlInput::kappa.
#pragma once

#include "softafford/types.hpp"

namespace softafford {

class FeatureFunction {
 public:
  virtual ~FeatureFunction() = default;
  /// Number of components o.
  virtual int size() const = 0;
  /// kappa (o) at s (d*e). Throws RuntimeFault on a wrong size or non-finite result.
  virtual Vector value(const Vector& s) const = 0;
  /// dkappa/ds (o x (d*e)) at s.
  virtual Matrix jacobian(const Vector& s) const = 0;
};

}  // namespace softafford
