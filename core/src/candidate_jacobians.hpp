// Marker Jacobians of candidate contacts for the affordance ranking (paper eq. 20), in two
// modes:
//   superposition: each contact's block with only that contact held (the paper's J_ij);
//   exact:         the blocks with all contacts of the combination held together.
//
// With a model that provides contact stiffness Jacobians (DeformationModel::
// contactJacobians), one solve with all N candidates held gives J_all = dq/da_all and the
// contact stiffness S = dF/da_all. T = S^{-1} maps contact forces to contact displacements,
// G = J_all T maps them to every node (the Green's functions at the candidates). Holding only
// psi and leaving the other candidates free is loading psi with forces f_psi and the others
// with none, so dq/da_psi = G_{:,psi} (T_psi,psi)^{-1}: a (d l)-sized solve per combination,
// no factorisation. Otherwise every combination (exact) or candidate (superposition) is a
// setContacts() and a jacobian() of the model.
#pragma once

#include <vector>

#include "softafford/deformation_model.hpp"

namespace softafford::core {

class CandidateJacobians {
 public:
  /// The model at the state to linearise about (its contacts are changed; markers kept).
  /// `use_greens_functions`: take the one-solve route when the model provides it.
  CandidateJacobians(DeformationModel& model, NodeList candidates, JacobianMode mode,
                     bool use_greens_functions = true);

  /// Candidate k's marker Jacobian block ds/du_k, (d*e) x d, with only k held (cached).
  const Matrix& single(int k);
  /// The blocks of every candidate of `combination` (candidate indices) held together.
  std::vector<Matrix> held(const std::vector<int>& combination);

  bool usesGreensFunctions() const { return greens_; }
  /// Jacobian solves of the model so far (jacobian() or contactJacobians() calls).
  int modelSolves() const { return solves_; }

 private:
  std::vector<Matrix> direct(const NodeList& nodes);
  std::vector<Matrix> fromGreens(const std::vector<int>& combination) const;

  DeformationModel& model_;
  NodeList candidates_;
  JacobianMode mode_;
  bool greens_ = false;
  int solves_ = 0;
  Matrix marker_greens_;  ///< Phi J_all T, (d*e) x (d*N)
  Matrix compliance_;     ///< T = S^{-1}, (d*N) x (d*N)
  std::vector<Matrix> single_;
};

}  // namespace softafford::core
