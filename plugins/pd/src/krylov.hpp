// Iterative solvers for the sensitivity systems H x = b, H the exact PD Hessian, preconditioned
// by the constant PD matrix A (its CHOLMOD factor):
//  - preconditioned conjugate gradients, several right-hand sides in lock step;
//  - preconditioned MINRES (H symmetric indefinite, e.g. under strong compression);
//  - the paper's fixed-point scheme (eq. 17): A x_{k+1} = b + (A - H) x_k.
// All stop on the relative residual ||b - H x|| <= tolerance * ||b|| (Euclidean norm), and
// early (unconverged) when an interrupt is requested (softafford/interrupt.hpp): they may run
// inside a parallel region, so they do not throw; their callers throw Interrupted.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace softafford::pd {

/// Applies an operator to every column of `in`.
using BlockOperator = std::function<void(const Eigen::MatrixXd& in, Eigen::MatrixXd& out)>;

struct KrylovStats {
  int iterations = 0;
  double residual = 0.0;  ///< final relative residual
  bool converged = false;
  bool negative_curvature = false;  ///< CG met p^T H p <= 0 (H not positive definite)
  bool diverged = false;            ///< fixed point: the residual grew without bound
};

/// PCG on every column of B (X holds the initial guesses, and receives the solutions).
/// `HX` (optional): H times the initial X, if the caller has it (saves one product).
std::vector<KrylovStats> blockPcg(const BlockOperator& H, const BlockOperator& precondition,
                                  const Eigen::MatrixXd& B, Eigen::MatrixXd& X, double tolerance,
                                  int max_iterations, const Eigen::MatrixXd* HX = nullptr);

/// Preconditioned MINRES for one right-hand side b (x: initial guess in, solution out). The
/// preconditioner must be symmetric positive definite.
KrylovStats minres(const BlockOperator& H, const BlockOperator& precondition,
                   const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                   int max_iterations);

/// Fixed-point iteration x <- x + A^{-1}(b - H x) on every column (paper eq. 17).
std::vector<KrylovStats> blockFixedPoint(const BlockOperator& H, const BlockOperator& solve_A,
                                         const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                                         double tolerance, int max_iterations);

}  // namespace softafford::pd
