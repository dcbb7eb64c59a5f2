// Every inequality constraint of the MPC problem in the solver's scaled variables
// u = x / a_max, as values c(u) <= 0 in units of a_max (see mpc_solver.hpp), in this order:
//   h*l norm rows        ||u_i,c||^2 - 1
//   h*H half-space rows  n^T u_i,c / |n| - b / (|n| a_max)   (H = problem.half_spaces.size())
//   R strain rows        direction_r . (u_0 + ... + u_{step_r}) - margin_r   (strain_rows.hpp)
#pragma once

#include "mpc_problem.hpp"
#include "strain_rows.hpp"

namespace softafford::mpc {

class ScaledConstraints {
 public:
  /// Keeps a reference to `problem`.
  ScaledConstraints(const MpcProblem& problem, bool prune_strain);

  int count() const { return norm_rows_ + half_space_rows_ + strain_.rows(); }
  int strainRowsPruned() const { return strain_.pruned; }
  /// Values (count()) at u (h*d*l); if `jacobian` is not null it receives the row-major
  /// count() x (h*d*l) derivative (NLopt's layout).
  void evaluate(const double* u, double* values, double* jacobian) const;
  /// Largest value at u (<= 0: feasible), units of a_max; -inf without constraints.
  double maxViolation(const Vector& u) const;
  /// Number of values above -tolerance at u.
  int activeCount(const Vector& u, double tolerance) const;

 private:
  const MpcProblem& p_;
  StrainRows strain_;
  int norm_rows_ = 0, half_space_rows_ = 0;
};

}  // namespace softafford::mpc
