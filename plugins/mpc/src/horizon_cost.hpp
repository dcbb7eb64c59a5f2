// The MPC cost over the horizon (paper eqs. 6 and 7) and its exact gradient.
//
//   s_{i+1} = s_0 + M (a_0 + ... + a_i),   C(x) = sum_{i=0}^{h-1} alpha^i L(kappa(s_{i+1}))
//   dC/da_j = sum_{i >= j} alpha^i M^T dkappa/ds(s_{i+1})^T Q (kappa(s_{i+1}) - kappa*)
//
// The features are evaluated at every predicted marker vector through the FeatureFunction, so
// the gradient is exact for the linear prediction with nonlinear features (no Gauss-Newton or
// finite-difference approximation). x in m (h*d*l), C in the loss's units.
#pragma once

#include "function_features.hpp"
#include "mpc_problem.hpp"

namespace softafford::mpc {

class HorizonCost {
 public:
  /// Keeps references: `problem` and `features` must outlive the object.
  HorizonCost(const MpcProblem& problem, const FeatureFunction& features);

  /// C(x); if `gradient` is not null it receives dC/dx (h*d*l).
  double evaluate(const Vector& x, Vector* gradient) const;
  /// Predicted markers s_{i+1} after the actions x, i = 0..h-1, one column each (d*e x h).
  Matrix predictedMarkers(const Vector& x) const;
  /// L(kappa) = 1/2 (kappa - kappa*)^T Q (kappa - kappa*).
  double loss(const Vector& kappa) const;
  /// The Gauss-Newton curvature of the first step's loss at s_0, trace(M^T K^T Q K M) with
  /// K = dkappa/ds(s_0), per m^2: the solver's scale for the cost.
  double curvatureScale() const;

 private:
  const MpcProblem& p_;
  const FeatureFunction& features_;
};

}  // namespace softafford::mpc
