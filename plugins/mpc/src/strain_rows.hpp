// The strain bounds of the MPC problem as scaled linear inequality rows, with provable pruning.
//
// Variables are scaled, u = x / a_max (x = [a_0; ...; a_{h-1}], m). For element e with
// S_e != 0 and step i (after actions 0..i), the bound eps_0,e + S_e (a_0 + ... + a_i) <= eps_max
// becomes, with n_e = S_e / |S_e| and U_i = u_0 + ... + u_i,
//     n_e . U_i - m_e <= 0,     m_e = (eps_max - eps_0,e) / (a_max |S_e|)
// (and -n_e . U_i - (eps_0,e - eps_min) / (a_max |S_e|) <= 0 for the lower bound): a row's value
// is the motion along the worst direction, in units of a_max, still left before the bound.
//
// Pruning (MpcSettings::prune_strain): with ||a_j,c|| <= a_max, |n_e . U_i| <= (i + 1) r_e,
// r_e = sum_c |n_e,c| (c: the contact blocks of n_e). A row with margin m_e > (i + 1) r_e
// cannot become active within the horizon of the linearised model, and only such rows are
// dropped. An element with S_e = 0 within its bounds can never become active either.
#pragma once

#include <vector>

#include "mpc_problem.hpp"
#include "softafford/types.hpp"

namespace softafford::mpc {

struct StrainRows {
  Matrix direction;       ///< R x (d*l): +n_e (upper bound) or -n_e (lower bound)
  Vector margin;          ///< R: m_e, units of a_max; a row's value is direction . U - margin
  std::vector<int> step;  ///< R: i, the bound is on U_i = u_0 + ... + u_i
  std::vector<int> element;
  std::vector<bool> upper;  ///< true: eps <= eps_max
  int pruned = 0;           ///< rows provably inactive, not listed
  int rows() const { return static_cast<int>(step.size()); }
};

/// Rows for `horizon` steps of `strain` with action bound a_max (m) over l contacts of d.
StrainRows buildStrainRows(const LinearStrain& strain, double max_action_norm, int dimension,
                           int contact_count, int horizon, bool prune);

/// The largest excess of eps over its bounds, max_e max(eps_e - eps_max, eps_min - eps_e, 0)
/// (strain units) for per-element strains `eps`.
double worstStrainViolation(const Vector& eps, double min, double max);

/// S = d eps / d a = G J: the model's strain gradient G = d eps / dq (E x (d*n), from
/// DeformationModel::strain(measure, eps, &G)) times its deformation Jacobian J = dq/da
/// ((d*n) x (d*l), DeformationModel::jacobian). E x (d*l).
Matrix strainActionJacobian(const SparseMatrix& strain_gradient, const Matrix& jacobian);

}  // namespace softafford::mpc
