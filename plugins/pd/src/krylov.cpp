#include "krylov.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "softafford/interrupt.hpp"

namespace softafford::pd {

namespace {
using Index = Eigen::Index;
Eigen::MatrixXd columns(const Eigen::MatrixXd& M, const std::vector<int>& idx) {
  Eigen::MatrixXd out(M.rows(), static_cast<Index>(idx.size()));
  for (size_t k = 0; k < idx.size(); ++k) out.col(k) = M.col(idx[k]);
  return out;
}
}  // namespace

std::vector<KrylovStats> blockPcg(const BlockOperator& H, const BlockOperator& precondition,
                                  const Eigen::MatrixXd& B, Eigen::MatrixXd& X, double tolerance,
                                  int max_iterations, const Eigen::MatrixXd* HX) {
  const Index m = B.cols();
  std::vector<KrylovStats> stats(m);
  if (X.rows() != B.rows() || X.cols() != m) {
    X.setZero(B.rows(), m);
    HX = nullptr;
  }
  Eigen::MatrixXd R = B, tmp;
  if (X.squaredNorm() > 0.0) {
    if (HX && HX->rows() == X.rows() && HX->cols() == m) {
      R -= *HX;
    } else {
      H(X, tmp);
      R -= tmp;
    }
  }
  Eigen::VectorXd bnorm(m);
  std::vector<int> active;
  for (Index j = 0; j < m; ++j) {
    bnorm(j) = B.col(j).norm();
    const double rel = bnorm(j) > 0.0 ? R.col(j).norm() / bnorm(j) : R.col(j).norm();
    stats[j].residual = rel;
    if (bnorm(j) == 0.0 && R.col(j).norm() == 0.0) {
      stats[j].converged = true;
    } else if (rel <= tolerance) {
      stats[j].converged = true;
    } else {
      active.push_back(static_cast<int>(j));
    }
  }
  if (active.empty()) return stats;
  Eigen::MatrixXd Z;
  precondition(columns(R, active), Z);
  Eigen::MatrixXd P(B.rows(), m);
  Eigen::VectorXd rz(m);
  for (size_t k = 0; k < active.size(); ++k) {
    P.col(active[k]) = Z.col(k);
    rz(active[k]) = R.col(active[k]).dot(Z.col(k));
  }
  for (int it = 1; it <= max_iterations && !active.empty(); ++it) {
    if (interruptRequested()) break;  // may run in a parallel region: the caller throws
    Eigen::MatrixXd HP;
    H(columns(P, active), HP);
    std::vector<int> still;
    for (size_t k = 0; k < active.size(); ++k) {
      const int j = active[k];
      stats[j].iterations = it;
      const double pHp = P.col(j).dot(HP.col(k));
      if (!(pHp > 0.0)) {
        stats[j].negative_curvature = true;
        continue;
      }
      const double alpha = rz(j) / pHp;
      X.col(j) += alpha * P.col(j);
      R.col(j) -= alpha * HP.col(k);
      stats[j].residual = R.col(j).norm() / bnorm(j);
      if (!std::isfinite(stats[j].residual)) continue;
      if (stats[j].residual <= tolerance) {
        stats[j].converged = true;
      } else {
        still.push_back(j);
      }
    }
    active.swap(still);
    if (active.empty()) break;
    precondition(columns(R, active), Z);
    for (size_t k = 0; k < active.size(); ++k) {
      const int j = active[k];
      const double rz_new = R.col(j).dot(Z.col(k));
      const double beta = rz_new / rz(j);
      rz(j) = rz_new;
      P.col(j) = Z.col(k) + beta * P.col(j);
    }
  }
  return stats;
}

KrylovStats minres(const BlockOperator& H, const BlockOperator& precondition,
                   const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                   int max_iterations) {
  KrylovStats stats;
  const Index n = b.size();
  if (x.size() != n) x.setZero(n);
  const double bnorm = b.norm();
  Eigen::MatrixXd tmp_in(n, 1), tmp_out;
  auto applyH = [&](const Eigen::VectorXd& v) {
    tmp_in.col(0) = v;
    H(tmp_in, tmp_out);
    return Eigen::VectorXd(tmp_out.col(0));
  };
  auto applyM = [&](const Eigen::VectorXd& v) {
    tmp_in.col(0) = v;
    precondition(tmp_in, tmp_out);
    return Eigen::VectorXd(tmp_out.col(0));
  };
  auto trueResidual = [&]() { return (b - applyH(x)).norm() / (bnorm > 0.0 ? bnorm : 1.0); };
  if (bnorm == 0.0 && x.squaredNorm() == 0.0) {
    stats.converged = true;
    return stats;
  }
  Eigen::VectorXd r1 = b - applyH(x);
  Eigen::VectorXd y = applyM(r1);
  double beta1 = r1.dot(y);
  if (beta1 <= 0.0) {
    stats.residual = trueResidual();
    stats.converged = stats.residual <= tolerance;
    return stats;
  }
  beta1 = std::sqrt(beta1);
  double oldb = 0.0, beta = beta1, dbar = 0.0, epsln = 0.0, phibar = beta1;
  double cs = -1.0, sn = 0.0;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n), w2 = w, r2 = r1, v;
  const double eps = std::numeric_limits<double>::epsilon();
  for (int it = 1; it <= max_iterations; ++it) {
    if (interruptRequested()) break;  // may run in a parallel region: the caller throws
    stats.iterations = it;
    v = y / beta;
    y = applyH(v);
    if (it >= 2) y -= (beta / oldb) * r1;
    const double alfa = v.dot(y);
    y -= (alfa / beta) * r2;
    r1 = r2;
    r2 = y;
    y = applyM(r2);
    oldb = beta;
    const double bb = r2.dot(y);
    beta = std::sqrt(std::max(bb, 0.0));
    const double oldeps = epsln;
    const double delta = cs * dbar + sn * alfa;
    const double gbar = sn * dbar - cs * alfa;
    epsln = sn * beta;
    dbar = -cs * beta;
    double gamma = std::hypot(gbar, beta);
    gamma = std::max(gamma, eps);
    cs = gbar / gamma;
    sn = beta / gamma;
    const double phi = cs * phibar;
    phibar = sn * phibar;
    const Eigen::VectorXd w1 = w2;
    w2 = w;
    w = (v - oldeps * w1 - delta * w2) / gamma;
    x += phi * w;
    if (phibar / beta1 <= tolerance || beta == 0.0) {
      stats.residual = trueResidual();
      if (stats.residual <= tolerance || beta == 0.0) break;
    }
  }
  stats.residual = trueResidual();
  stats.converged = stats.residual <= tolerance;
  return stats;
}

std::vector<KrylovStats> blockFixedPoint(const BlockOperator& H, const BlockOperator& solve_A,
                                         const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                                         double tolerance, int max_iterations) {
  const Index m = B.cols();
  std::vector<KrylovStats> stats(m);
  if (X.rows() != B.rows() || X.cols() != m) X.setZero(B.rows(), m);
  Eigen::VectorXd bnorm(m);
  for (Index j = 0; j < m; ++j) bnorm(j) = std::max(B.col(j).norm(), 1e-300);
  std::vector<int> active;
  for (Index j = 0; j < m; ++j) active.push_back(static_cast<int>(j));
  Eigen::MatrixXd HX, D;
  for (int it = 0; it <= max_iterations && !active.empty(); ++it) {
    if (interruptRequested()) break;  // may run in a parallel region: the caller throws
    Eigen::MatrixXd Xa = columns(X, active);
    H(Xa, HX);
    Eigen::MatrixXd R = columns(B, active) - HX;
    std::vector<int> still;
    for (size_t k = 0; k < active.size(); ++k) {
      const int j = active[k];
      stats[j].iterations = it;
      stats[j].residual = R.col(k).norm() / bnorm(j);
      if (stats[j].residual <= tolerance) {
        stats[j].converged = true;
      } else if (!std::isfinite(stats[j].residual) || stats[j].residual > 1e8) {
        stats[j].diverged = true;
      } else if (it < max_iterations) {
        still.push_back(static_cast<int>(k));
      }
    }
    if (still.empty()) break;
    Eigen::MatrixXd Rs(R.rows(), static_cast<Index>(still.size()));
    for (size_t k = 0; k < still.size(); ++k) Rs.col(k) = R.col(still[k]);
    solve_A(Rs, D);
    std::vector<int> next;
    for (size_t k = 0; k < still.size(); ++k) {
      const int j = active[still[k]];
      X.col(j) += D.col(k);
      next.push_back(j);
    }
    active.swap(next);
  }
  return stats;
}

}  // namespace softafford::pd
