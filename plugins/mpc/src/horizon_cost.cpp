#include "horizon_cost.hpp"

#include <cmath>

#include "softafford/config_error.hpp"

namespace softafford::mpc {

HorizonCost::HorizonCost(const MpcProblem& problem, const FeatureFunction& features)
    : p_(problem), features_(features) {}

double HorizonCost::loss(const Vector& kappa) const {
  const Vector r = kappa - p_.kappa_target;
  return 0.5 * r.dot(p_.weights.cwiseProduct(r));
}

Matrix HorizonCost::predictedMarkers(const Vector& x) const {
  const Index n_a = p_.actionSize();
  Matrix s(p_.markers.size(), p_.horizon);
  Vector current = p_.markers;
  for (int i = 0; i < p_.horizon; ++i) {
    current += p_.marker_jacobian * x.segment(static_cast<Index>(i) * n_a, n_a);
    s.col(i) = current;
  }
  return s;
}

double HorizonCost::evaluate(const Vector& x, Vector* gradient) const {
  const Index n_a = p_.actionSize();
  const Matrix s = predictedMarkers(x);
  Vector kappa;
  Matrix dkappa_ds;
  double cost = 0.0, weight = 1.0;
  // g_i = alpha^i M^T dL/ds(s_{i+1}); dC/da_j is the sum of g_i over i >= j.
  Matrix g(n_a, p_.horizon);
  for (int i = 0; i < p_.horizon; ++i, weight *= p_.discount) {
    kappa = features_.value(s.col(i));
    dkappa_ds = features_.jacobian(s.col(i));
    if (kappa.size() != p_.kappa_target.size() || dkappa_ds.rows() != kappa.size() ||
        dkappa_ds.cols() != s.rows() || !kappa.allFinite() || !dkappa_ds.allFinite())
      throw RuntimeFault(
          "mpc: the features returned an invalid value or Jacobian at predicted "
          "step " +
          std::to_string(i + 1));
    cost += weight * loss(kappa);
    if (gradient != nullptr) {
      const Vector dL_ds = dkappa_ds.transpose() * p_.weights.cwiseProduct(kappa - p_.kappa_target);
      g.col(i) = weight * (p_.marker_jacobian.transpose() * dL_ds);
    }
  }
  if (gradient != nullptr) {
    gradient->resize(x.size());
    Vector tail = Vector::Zero(n_a);
    for (int j = p_.horizon - 1; j >= 0; --j) {
      tail += g.col(j);
      gradient->segment(static_cast<Index>(j) * n_a, n_a) = tail;
    }
  }
  return cost;
}

double HorizonCost::curvatureScale() const {
  const Matrix dkappa_ds = features_.jacobian(p_.markers);
  if (dkappa_ds.rows() != p_.weights.size() || dkappa_ds.cols() != p_.markers.size())
    throw RuntimeFault("mpc: the features' Jacobian has the wrong size at the measured markers");
  const Matrix km = dkappa_ds * p_.marker_jacobian;  // o x (d*l)
  return (km.transpose() * p_.weights.asDiagonal() * km).trace();
}

}  // namespace softafford::mpc
