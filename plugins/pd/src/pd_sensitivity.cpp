// Jacobian dq/da and vector-Jacobian products of the PD model (paper eqs. 12-17).
//
// With the prescribed (fixed, contact) dofs eliminated, grad_f g(q_f, q_b) = 0 gives
// dq_f/da = H_ff^{-1} B with B = -H_fc E, and dL/da = g_c + B^T beta with H_ff beta = g_f
// (one adjoint solve). H is the exact Hessian at the current state (mass term in Step mode).
#include <Eigen/QR>
#include <algorithm>
#include <string>

#include "krylov.hpp"
#include "message_format.hpp"
#include "pd_model.hpp"
#include "softafford/config_error.hpp"
#include "softafford/interrupt.hpp"

namespace softafford::pd {

namespace {
// Jacobians whose span gives the next Jacobian's initial guess (the last one included).
// Measured along pd_bench's trajectories (tets 2197 / 2D 1681, PCG iterations per cycle with
// the kept Hessian factor): last one or its linear extrapolation 2.68 / 2.90; span of 2: 2.56 /
// 2.86; 3: 2.10-2.15 / 2.44-2.46; 4: 1.87-1.95 / 2.19-2.21; 5: 1.85-1.90 / 2.19-2.20 (each
// basis vector costs one product with H of the Jacobian's columns).
constexpr int kWarmStartBasis = 4;

SystemMode systemMode(JacobianMode mode) {
  return mode == JacobianMode::Step ? SystemMode::Step : SystemMode::Static;
}
}  // namespace

std::vector<KrylovStats> PdModel::solveColumns(SystemMode mode, const Eigen::MatrixXd& B,
                                               Eigen::MatrixXd& X, const SensitivitySettings& s,
                                               const CholmodFactor* hessian_factor,
                                               bool allow_minres, bool* minres_used,
                                               const Eigen::MatrixXd* HX) {
  const bool krylov = s.solver == SensitivitySolver::Krylov;
  const Index m = B.cols();
  // Columns in parallel, unless the system is so small that a thread costs more than it gains.
  const int chunks = B.rows() < 1000 ? 1 : static_cast<int>(std::min<Index>(settings_.threads, m));
  std::vector<KrylovStats> stats(m);
  bool used_minres = false;
#pragma omp parallel for num_threads(chunks) schedule(static, 1) if (chunks > 1)
  for (int c = 0; c < chunks; ++c) {
    const Index begin = m * c / chunks, end = m * (c + 1) / chunks;
    CholmodFactor::Workspace* ws = workspaces_[c].get();
    BlockOperator H = [&](const Eigen::MatrixXd& in, Eigen::MatrixXd& out) {
      system_->multiplyHessian(in, out);
    };
    BlockOperator precondition = [&, ws](const Eigen::MatrixXd& in, Eigen::MatrixXd& out) {
      if (hessian_factor) {
        hessian_factor->solve(in, out, ws);
      } else {
        system_->applyPreconditioner(mode, in, out, ws);
      }
    };
    const Eigen::MatrixXd Bc = B.middleCols(begin, end - begin);
    Eigen::MatrixXd Xc = X.middleCols(begin, end - begin);
    const Eigen::MatrixXd HXc =
        HX ? Eigen::MatrixXd(HX->middleCols(begin, end - begin)) : Eigen::MatrixXd();
    std::vector<KrylovStats> st =
        krylov
            ? blockPcg(H, precondition, Bc, Xc, s.tolerance, s.max_iterations, HX ? &HXc : nullptr)
            : blockFixedPoint(H, precondition, Bc, Xc, s.tolerance, s.max_iterations);
    for (Index j = 0; j < Bc.cols(); ++j) {
      if (krylov && allow_minres && st[j].negative_curvature) {
        // H is indefinite here (e.g. strong compression): MINRES handles it (both
        // preconditioners are positive definite).
        Eigen::VectorXd x = Eigen::VectorXd::Zero(Bc.rows());
        const int used = st[j].iterations;
        st[j] = minres(H, precondition, Bc.col(j), x, s.tolerance, s.max_iterations);
        st[j].iterations += used;
        Xc.col(j) = x;
#pragma omp atomic write
        used_minres = true;
      }
      X.col(begin + j) = Xc.col(j);
      stats[begin + j] = st[j];
    }
  }
  throwIfInterrupted("pd: Krylov solve");  // the iterations stopped early (krylov.hpp)
  if (used_minres && minres_used) *minres_used = true;
  return stats;
}

SolveReport PdModel::solveSensitivity(SystemMode mode, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                                      const SensitivitySettings& s, bool allow_minres,
                                      bool* negative_curvature, const Eigen::MatrixXd* HX) {
  SolveReport report;
  const bool krylov = s.solver == SensitivitySolver::Krylov;
  report.method = krylov ? "krylov" : "fixed-point";
  report.tolerance = s.tolerance;
  // X is the initial guess if it has the right shape (warm start), else zero.
  if (X.rows() != B.rows() || X.cols() != B.cols() || !X.allFinite()) {
    X.setZero(B.rows(), B.cols());
    HX = nullptr;
  }
  if (HX && (HX->rows() != B.rows() || HX->cols() != B.cols())) HX = nullptr;
  if (B.cols() == 0 || B.rows() == 0) return report;
  system_->factor(mode);  // surfaces a singular static problem before the parallel region
  HessianPreconditioner* lagged = nullptr;
  std::string fallback;
  if (krylov && s.preconditioner == SensitivityPreconditioner::Hessian) {
    HessianPreconditioner& hp = hessian_preconditioner_[mode == SystemMode::Step ? 0 : 1];
    if (hp.prepare(system_->hessian().H)) {
      lagged = &hp;
      report.method = "krylov-hessian";
    } else {
      fallback = hp.error();
      report.method = "krylov-pd-fallback";
    }
  }
  bool minres_used = false;
  const int columns = static_cast<int>(B.cols());
  const Index hessian_nonzeros = system_->hessian().H.nonZeros();
  // An older factor gets as many iterations as a new factorisation would cost; then the
  // Hessian is refactorised and the solve continues from where it stopped.
  SensitivitySettings first = s;
  if (lagged && !lagged->isCurrent())
    first.max_iterations =
        std::min(s.max_iterations, lagged->iterationBudget(columns, hessian_nonzeros));
  std::vector<KrylovStats> stats = solveColumns(
      mode, B, X, first, lagged ? &lagged->factor() : nullptr, allow_minres, &minres_used, HX);
  auto allConverged = [&] {
    return std::all_of(stats.begin(), stats.end(),
                       [](const KrylovStats& k) { return k.converged; });
  };
  auto worstIterations = [&] {
    int worst = 0;
    for (const KrylovStats& k : stats) worst = std::max(worst, k.iterations);
    return worst;
  };
  int iterations = worstIterations();
  int with_this_factor = iterations;
  if (lagged && !allConverged() && !lagged->isCurrent()) {
    // The old factor preconditioned too poorly: refactorise at this state and continue from X.
    if (lagged->refresh(system_->hessian().H)) {
      stats = solveColumns(mode, B, X, s, &lagged->factor(), allow_minres, &minres_used);
    } else {
      fallback = lagged->error();
      lagged = nullptr;
      report.method = "krylov-pd-fallback";
      stats = solveColumns(mode, B, X, s, nullptr, allow_minres, &minres_used);
    }
    with_this_factor = worstIterations();
    iterations += with_this_factor;
  }
  if (lagged) lagged->recordSolve(with_this_factor, columns, hessian_nonzeros);
  if (negative_curvature)
    *negative_curvature = std::any_of(stats.begin(), stats.end(),
                                      [](const KrylovStats& k) { return k.negative_curvature; });
  if (minres_used) report.method += "+minres";
  report.iterations = iterations;
  report.converged = allConverged();
  for (const KrylovStats& k : stats) report.residual = std::max(report.residual, k.residual);
  if (!report.converged) {
    bool diverged = false;
    for (const KrylovStats& st : stats) diverged = diverged || st.diverged;
    report.message = "pd: " + report.method + " sensitivity solve did not reach the relative " +
                     "residual " + shortNumber(s.tolerance) + " in " +
                     std::to_string(s.max_iterations) + " iterations (worst residual " +
                     shortNumber(report.residual) + ")";
    if (diverged)
      report.message +=
          "; the fixed-point iteration diverges (spectral radius of A^{-1} dA "
          ">= 1): use jacobian.solver: krylov";
  }
  if (!fallback.empty() && !report.converged)
    report.message += "; the Hessian preconditioner was not used (" + fallback +
                      "), the PD matrix preconditioned instead";
  return report;
}

SolveReport PdModel::jacobian(JacobianMode mode, Matrix& J) {
  const int d = mesh_.dimension, l = contactCount();
  const SystemMode sm = systemMode(mode);
  system_->factor(sm);  // throws if a static problem is undetermined
  const PdHessian& hessian = system_->assembleHessian(sm, stateMatrix(q_));
  // Warm start from the last Jacobians of this mode (same contacts): the state usually moved
  // little since, so far fewer iterations are needed; the tolerance is enforced regardless.
  // Each column's guess is the combination of that column in the last kWarmStartBasis
  // Jacobians that is closest to the solution in H's energy norm (a Galerkin projection on
  // their span, which holds the last one and its polynomial extrapolations along a smooth
  // trajectory): one product with H for all of them, a small solve per column.
  const int k = sm == SystemMode::Step ? 0 : 1;
  Eigen::MatrixXd& Z = warm_jacobian_[k];
  std::vector<Eigen::MatrixXd>& history = jacobian_history_[k];
  const Index m = hessian.B.cols();
  auto fits = [&](const Eigen::MatrixXd& A) {
    return A.rows() == hessian.B.rows() && A.cols() == m;
  };
  if (!fits(Z)) history.clear();
  Eigen::MatrixXd HZ;  // H Z of the guess: PCG's first residual needs no new product
  if (fits(Z) && !history.empty()) {
    const int basis = 1 + static_cast<int>(history.size());
    Eigen::MatrixXd guesses(Z.rows(), basis * m), products;
    guesses.leftCols(m) = Z;
    for (int b = 1; b < basis; ++b) guesses.middleCols(b * m, m) = history[b - 1];
    system_->multiplyHessian(guesses, products);
    Eigen::MatrixXd guess(Z.rows(), m), H_guess(Z.rows(), m);
    using Columns = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
    const Index rows = Z.rows();
    for (Index j = 0; j < m; ++j) {
      // Column j of every basis Jacobian (and its product with H), in place: m columns apart.
      const Columns G(guesses.data() + j * rows, rows, basis, Eigen::OuterStride<>(m * rows));
      const Columns HG(products.data() + j * rows, rows, basis, Eigen::OuterStride<>(m * rows));
      // A last Jacobian that already meets the tolerance (the same state again) is kept as
      // it is, so that repeated calls at one state give the same Jacobian to the bit.
      const double b_norm = hessian.B.col(j).norm();
      if ((hessian.B.col(j) - HG.col(0)).norm() <= settings_.jacobian.tolerance * b_norm) {
        guess.col(j) = G.col(0);
        H_guess.col(j) = HG.col(0);
        continue;
      }
      const Eigen::MatrixXd A = G.transpose() * HG;  // symmetric positive (semi)definite
      const Eigen::VectorXd rhs = G.transpose() * hessian.B.col(j);
      // Nearly parallel history columns make A nearly singular: the pivoted QR drops the
      // directions below its threshold (relative to A's largest pivot).
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
      qr.setThreshold(1e-12);
      Eigen::VectorXd c = qr.solve(rhs);
      if (!c.allFinite()) c = Eigen::VectorXd::Unit(basis, 0);
      guess.col(j) = G * c;
      H_guess.col(j) = HG * c;
    }
    history.insert(history.begin(), Z);
    Z = std::move(guess);
    HZ = std::move(H_guess);
  } else if (fits(Z)) {
    history.insert(history.begin(), Z);
  }
  if (static_cast<int>(history.size()) > kWarmStartBasis - 1) history.resize(kWarmStartBasis - 1);
  SolveReport report = solveSensitivity(sm, hessian.B, Z, settings_.jacobian, true, nullptr,
                                        HZ.size() > 0 ? &HZ : nullptr);
  J.setZero(static_cast<Index>(d) * mesh_.nodeCount(), static_cast<Index>(d) * l);
  const std::vector<int>& free_nodes = system_->freeNodes();
  for (size_t f = 0; f < free_nodes.size(); ++f)
    J.middleRows(d * free_nodes[f], d) = Z.middleRows(d * f, d);
  for (int j = 0; j < l; ++j) J.block(d * contacts_[j], d * j, d, d).setIdentity();
  return report;
}

SolveReport PdModel::contactJacobians(JacobianMode mode, Matrix& J, Matrix& S) {
  const SolveReport report = jacobian(mode, J);
  const SystemMode sm = systemMode(mode);
  const Eigen::MatrixXd& Z = warm_jacobian_[sm == SystemMode::Step ? 0 : 1];  // J's free rows
  const PdHessian& hessian = system_->assembleHessian(sm, stateMatrix(q_));
  S = system_->contactHessian(sm, stateMatrix(q_)) - hessian.B.transpose() * Z;
  return report;
}

SolveReport PdModel::vectorJacobianProduct(JacobianMode mode, const Vector& dL_dq, Vector& dL_da) {
  const int d = mesh_.dimension, l = contactCount();
  if (dL_dq.size() != q_.size())
    throw RuntimeFault("pd: vectorJacobianProduct expects dL/dq of size " +
                       std::to_string(q_.size()) + ", got " + std::to_string(dL_dq.size()));
  const SystemMode sm = systemMode(mode);
  system_->factor(sm);
  const PdHessian& hessian = system_->assembleHessian(sm, stateMatrix(q_));
  const std::vector<int>& free_nodes = system_->freeNodes();
  Eigen::MatrixXd g(static_cast<Index>(d) * free_nodes.size(), 1);
  for (size_t f = 0; f < free_nodes.size(); ++f)
    g.block(d * f, 0, d, 1) = dL_dq.segment(d * free_nodes[f], d);
  Eigen::MatrixXd beta;  // a fresh adjoint: dL/dq changes arbitrarily between calls
  SolveReport report = solveSensitivity(sm, g, beta, settings_.jacobian);
  dL_da.resize(static_cast<Index>(d) * l);
  for (int j = 0; j < l; ++j) dL_da.segment(d * j, d) = dL_dq.segment(d * contacts_[j], d);
  if (beta.size() > 0) dL_da += hessian.B.transpose() * beta.col(0);
  return report;
}

}  // namespace softafford::pd
