#include "candidate_jacobians.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <string>

#include "softafford/config_error.hpp"

namespace softafford::core {
namespace {

void requireConverged(const SolveReport& report) {
  if (!report.converged) throw RuntimeFault("affordance: Jacobian solve failed: " + report.message);
}

}  // namespace

CandidateJacobians::CandidateJacobians(DeformationModel& model, NodeList candidates,
                                       JacobianMode mode, bool use_greens_functions)
    : model_(model), candidates_(std::move(candidates)), mode_(mode) {
  single_.resize(candidates_.size());
  greens_ = use_greens_functions && model_.providesContactJacobians();
  if (!greens_) return;
  const int d = model_.dimension();
  const int n = d * static_cast<int>(candidates_.size());
  model_.setContacts(candidates_);
  Matrix J, S;
  requireConverged(model_.contactJacobians(mode_, J, S));
  ++solves_;
  if (S.rows() != n || S.cols() != n || J.cols() != n)
    throw RuntimeFault("affordance: the model's contact Jacobians have the wrong size");
  // S is symmetric positive definite for a tissue anchored by fixed nodes; LU also takes an
  // indefinite one (a compressed state).
  const Eigen::PartialPivLU<Matrix> lu(0.5 * (S + S.transpose()));
  compliance_ = lu.inverse();
  if (!compliance_.allFinite())
    throw RuntimeFault(
        "affordance: the contact stiffness of the candidates is singular (is the tissue held "
        "by fixed nodes?)");
  marker_greens_ = (model_.markerMatrix() * J) * compliance_;
}

std::vector<Matrix> CandidateJacobians::direct(const NodeList& nodes) {
  const int d = model_.dimension();
  model_.setContacts(nodes);
  Matrix J;
  requireConverged(model_.jacobian(mode_, J));
  ++solves_;
  const Matrix M = model_.markerMatrix() * J;
  std::vector<Matrix> blocks;
  for (std::size_t j = 0; j < nodes.size(); ++j) blocks.push_back(M.middleCols(d * j, d));
  return blocks;
}

std::vector<Matrix> CandidateJacobians::fromGreens(const std::vector<int>& combination) const {
  const int d = model_.dimension();
  const int l = static_cast<int>(combination.size());
  const Index rows = marker_greens_.rows();
  Matrix G(rows, d * l), T(d * l, d * l);
  for (int a = 0; a < l; ++a) {
    G.middleCols(d * a, d) = marker_greens_.middleCols(d * combination[a], d);
    for (int b = 0; b < l; ++b)
      T.block(d * a, d * b, d, d) = compliance_.block(d * combination[a], d * combination[b], d, d);
  }
  // G T^{-1}: solve T^T X^T = G^T (T is symmetric).
  const Matrix M = T.ldlt().solve(G.transpose()).transpose();
  std::vector<Matrix> blocks;
  for (int a = 0; a < l; ++a) blocks.push_back(M.middleCols(d * a, d));
  return blocks;
}

const Matrix& CandidateJacobians::single(int k) {
  Matrix& block = single_.at(k);
  if (block.size() == 0)
    block = greens_ ? fromGreens({k}).front() : direct({candidates_.at(k)}).front();
  return block;
}

std::vector<Matrix> CandidateJacobians::held(const std::vector<int>& combination) {
  if (greens_) return fromGreens(combination);
  NodeList nodes;
  for (int k : combination) nodes.push_back(candidates_.at(k));
  return direct(nodes);
}

}  // namespace softafford::core
