#include "strain_rows.hpp"

#include <algorithm>
#include <stdexcept>

namespace softafford::mpc {

StrainRows buildStrainRows(const LinearStrain& strain, double max_action_norm, int dimension,
                           int contact_count, int horizon, bool prune) {
  const Index n_a = static_cast<Index>(dimension) * contact_count;
  const Index elements = strain.current.size();
  struct Candidate {
    int element;
    bool upper;
    int first_step;  // first step at which the row can become active
  };
  std::vector<Candidate> kept;
  StrainRows rows;
  Vector norms(elements), reach(elements);
  for (Index e = 0; e < elements; ++e) {
    norms(e) = strain.jacobian.row(e).norm();
    double r = 0.0;
    for (int c = 0; c < contact_count; ++c)
      r += strain.jacobian.row(e).segment(static_cast<Index>(c) * dimension, dimension).norm();
    reach(e) = norms(e) > 0.0 ? r / norms(e) : 0.0;
  }
  for (Index e = 0; e < elements; ++e) {
    for (bool upper : {true, false}) {
      const double excess = upper ? strain.current(e) - strain.max : strain.min - strain.current(e);
      if (norms(e) == 0.0) {
        // Constant strain: satisfied forever, or violated whatever the action (the solver's
        // infeasible-start path reports it).
        if (excess <= 0.0) rows.pruned += horizon;
        continue;
      }
      const double margin = -excess / (max_action_norm * norms(e));
      int first = 0;
      if (prune)
        while (first < horizon && margin > (first + 1) * reach(e) * (1.0 + 1e-12)) ++first;
      rows.pruned += first;
      if (first < horizon) kept.push_back({static_cast<int>(e), upper, first});
    }
  }
  Index count = 0;
  for (const Candidate& k : kept) count += horizon - k.first_step;
  rows.direction.resize(count, n_a);
  rows.margin.resize(count);
  Index r = 0;
  for (const Candidate& k : kept) {
    const Index e = k.element;
    const double excess = k.upper ? strain.current(e) - strain.max : strain.min - strain.current(e);
    const double sign = k.upper ? 1.0 : -1.0;
    for (int i = k.first_step; i < horizon; ++i, ++r) {
      rows.direction.row(r) = sign * strain.jacobian.row(e) / norms(e);
      rows.margin(r) = -excess / (max_action_norm * norms(e));
      rows.step.push_back(i);
      rows.element.push_back(k.element);
      rows.upper.push_back(k.upper);
    }
  }
  return rows;
}

double worstStrainViolation(const Vector& eps, double min, double max) {
  double worst = 0.0;
  for (Index e = 0; e < eps.size(); ++e) worst = std::max({worst, eps(e) - max, min - eps(e)});
  return worst;
}

Matrix strainActionJacobian(const SparseMatrix& strain_gradient, const Matrix& jacobian) {
  if (strain_gradient.cols() != jacobian.rows())
    throw std::invalid_argument(
        "mpc: the strain gradient has " + std::to_string(strain_gradient.cols()) +
        " columns, the deformation Jacobian " + std::to_string(jacobian.rows()) + " rows");
  return strain_gradient * jacobian;
}

}  // namespace softafford::mpc
