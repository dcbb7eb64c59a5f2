#include "scaled_constraints.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace softafford::mpc {

ScaledConstraints::ScaledConstraints(const MpcProblem& problem, bool prune_strain)
    : p_(problem),
      norm_rows_(problem.horizon * problem.contact_count),
      half_space_rows_(problem.horizon * static_cast<int>(problem.half_spaces.size())) {
  if (problem.strain)
    strain_ = buildStrainRows(*problem.strain, problem.max_action_norm, problem.dimension,
                              problem.contact_count, problem.horizon, prune_strain);
}

void ScaledConstraints::evaluate(const double* u_data, double* values, double* jacobian) const {
  const int d = p_.dimension, n_a = p_.actionSize(), n = p_.variableCount();
  const Eigen::Map<const Vector> u(u_data, n);
  if (jacobian != nullptr) std::fill(jacobian, jacobian + static_cast<Index>(count()) * n, 0.0);
  int row = 0;
  for (int i = 0; i < p_.horizon; ++i)
    for (int c = 0; c < p_.contact_count; ++c, ++row) {
      const Index at = static_cast<Index>(i) * n_a + static_cast<Index>(c) * d;
      values[row] = u.segment(at, d).squaredNorm() - 1.0;
      if (jacobian != nullptr)
        for (int k = 0; k < d; ++k)
          jacobian[static_cast<Index>(row) * n + at + k] = 2.0 * u(at + k);
    }
  for (int i = 0; i < p_.horizon; ++i)
    for (const HalfSpace& h : p_.half_spaces) {
      const Index at = static_cast<Index>(i) * n_a + static_cast<Index>(h.contact) * d;
      const double length = h.normal.norm();
      values[row] =
          h.normal.dot(u.segment(at, d)) / length - h.offset / (length * p_.max_action_norm);
      if (jacobian != nullptr)
        for (int k = 0; k < d; ++k)
          jacobian[static_cast<Index>(row) * n + at + k] = h.normal(k) / length;
      ++row;
    }
  if (strain_.rows() == 0) return;
  // Cumulative actions U_i = u_0 + ... + u_i.
  Matrix cumulative(n_a, p_.horizon);
  Vector sum = Vector::Zero(n_a);
  for (int i = 0; i < p_.horizon; ++i) {
    sum += u.segment(static_cast<Index>(i) * n_a, n_a);
    cumulative.col(i) = sum;
  }
  for (int r = 0; r < strain_.rows(); ++r, ++row) {
    const int step = strain_.step[r];
    values[row] = strain_.direction.row(r).dot(cumulative.col(step)) - strain_.margin(r);
    if (jacobian != nullptr)
      for (int j = 0; j <= step; ++j)
        for (int k = 0; k < n_a; ++k)
          jacobian[static_cast<Index>(row) * n + static_cast<Index>(j) * n_a + k] =
              strain_.direction(r, k);
  }
}

double ScaledConstraints::maxViolation(const Vector& u) const {
  std::vector<double> values(count());
  evaluate(u.data(), values.data(), nullptr);
  double worst = -std::numeric_limits<double>::infinity();
  for (double v : values) worst = std::max(worst, v);
  return worst;
}

int ScaledConstraints::activeCount(const Vector& u, double tolerance) const {
  std::vector<double> values(count());
  evaluate(u.data(), values.data(), nullptr);
  return static_cast<int>(
      std::count_if(values.begin(), values.end(), [&](double v) { return v > -tolerance; }));
}

}  // namespace softafford::mpc
