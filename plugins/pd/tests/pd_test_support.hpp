// Helpers for the PD model tests: models built from SDK meshes, and central finite
// differences of the converged step / static maps.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "pd_model.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford::pd::test {

/// Settings with tight forward solves (Newton to 1e-13 m) and tight sensitivity solves.
inline PdSettings tightSettings() {
  PdSettings s;
  s.step = {ForwardSolver::Newton, 60, 1e-13};
  s.statics = {ForwardSolver::Newton, 100, 1e-13};
  s.jacobian = {SensitivitySolver::Krylov, 1e-12, 1000};
  return s;
}

/// Nodes of `mesh` whose coordinate `axis` equals `value` (within 1e-9).
inline NodeList nodesAt(const Mesh& mesh, int axis, double value) {
  NodeList out;
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (std::abs(mesh.rest(mesh.dimension * i + axis) - value) < 1e-9) out.push_back(i);
  return out;
}

/// Central FD of q(a) through step (Step) or solveStatic (Static) from state (q0, v0).
/// Leaves the model in the state reached with a0.
inline Matrix finiteDifferenceJacobian(PdModel& model, JacobianMode mode, const Vector& q0,
                                       const Vector& v0, const Vector& a0, double eps) {
  Matrix J(q0.size(), a0.size());
  auto run = [&](const Vector& a) {
    model.setState(q0, v0);
    SolveReport r = mode == JacobianMode::Step ? model.step(a) : model.solveStatic(a);
    EXPECT_TRUE(r.converged) << r.message;
    return model.positions();
  };
  for (Index j = 0; j < a0.size(); ++j) {
    Vector ap = a0, am = a0;
    ap(j) += eps;
    am(j) -= eps;
    const Vector qp = run(ap);
    const Vector qm = run(am);
    J.col(j) = (qp - qm) / (2.0 * eps);
  }
  run(a0);
  return J;
}

/// max_j ||A_j - B_j|| / ||B_j|| over columns.
inline double maxRelativeColumnError(const Matrix& A, const Matrix& B) {
  double worst = 0.0;
  for (Index j = 0; j < A.cols(); ++j)
    worst = std::max(worst, (A.col(j) - B.col(j)).norm() / std::max(B.col(j).norm(), 1e-300));
  return worst;
}

}  // namespace softafford::pd::test
