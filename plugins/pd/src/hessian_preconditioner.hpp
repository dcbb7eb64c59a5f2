// The `hessian` preconditioner of the sensitivity solves: a CHOLMOD factor of the exact PD
// Hessian H_ff, kept across calls ("lagged") while it still preconditions well.
//
// Along a trajectory the Hessian changes little between control steps, so the factor of an
// earlier H makes PCG converge in a few iterations. A fresh factor solves in one iteration;
// each further iteration costs one solve with the factor and one product with H per column.
// The factor is renewed (numeric only: the pattern of H_ff is fixed per contact set) once the
// extra iterations spent since the last factorisation would have paid for a new one
// (ski-rental rule, costs from CHOLMOD's flop counts), or within a solve once an old factor
// has used as many iterations as a factorisation costs. PCG enforces the tolerance of every
// solve, however old the factor.
#pragma once

#include <Eigen/SparseCore>
#include <string>

#include "cholmod_factor.hpp"

namespace softafford::pd {

class HessianPreconditioner {
 public:
  /// Factors with at least this many entries in L are applied in single precision
  /// (CholmodFactor::setSinglePrecisionSolves: L's values rounded to float, everything else
  /// double; PCG still enforces the tolerance in double). Such factors no longer fit the
  /// caches, and the solves are bound by reading L: tets 2197 (1.43 M entries) solve 27 %
  /// faster, tets 1000 (0.48 M) only 5 %, while a fresh factor then needs 2 PCG iterations
  /// instead of 1 (docs/performance.md). Default 2^20 (8 MB of doubles). Process-wide; tests
  /// lower it to cover the single-precision path on small meshes.
  static void setSinglePrecisionMinimum(double factor_entries);
  static double singlePrecisionMinimum();
  /// Ensures a factor for the next solve with Hessian H (d n_f square, symmetric): keeps the
  /// current one unless it is missing or marked stale, else factorises H. Returns false (see
  /// error()) if H is not positive definite; the caller then uses the PD-matrix preconditioner.
  /// After a failed factorisation the next 1, 2, 4, ... 32 calls (doubling with each further
  /// failure, reset by a success) return false without trying: an H that stays indefinite
  /// (e.g. under strong compression) would otherwise cost a factorisation on every call.
  bool prepare(const Eigen::SparseMatrix<double, Eigen::RowMajor>& H);
  /// Factorises H now (the old factor preconditioned too poorly).
  bool refresh(const Eigen::SparseMatrix<double, Eigen::RowMajor>& H);
  /// Records a solve of `columns` right-hand sides that took `iterations` PCG iterations;
  /// marks the factor stale once the extra iterations have cost as much as a factorisation.
  void recordSolve(int iterations, int columns, Eigen::Index hessian_nonzeros);
  /// PCG iterations with `columns` right-hand sides that cost as much as one factorisation
  /// (factorizationCost(), at least 8): the budget of a solve with an older factor before it
  /// is renewed.
  int iterationBudget(int columns, Eigen::Index hessian_nonzeros) const;
  /// The price of one numeric factorisation in solve flops: CHOLMOD's flop count, times 4 for
  /// a simplicial factor (which runs at about a quarter of the solves' rate per flop).
  double factorizationCost() const;
  /// True if the factor is of the matrix passed to the last prepare()/refresh().
  bool isCurrent() const { return current_; }
  /// Number of numeric factorisations so far (diagnostics, benchmarks).
  int factorizations() const { return factorizations_; }
  /// Forgets the factor (the next prepare() factorises); keeps the symbolic analysis.
  void markStale() { stale_ = true; }
  /// Forgets everything, including the analysis (the sparsity pattern changed).
  void clear();

  const CholmodFactor& factor() const { return factor_; }
  const std::string& error() const { return error_; }

 private:
  CholmodFactor factor_;
  bool analysed_ = false, stale_ = true, current_ = false;
  int factorizations_ = 0;
  double extra_cost_ = 0.0;  ///< flops of iterations beyond the first since the factorisation
  int skip_remaining_ = 0;   ///< calls to prepare() left that fail without trying
  int backoff_ = 0;          ///< the skip after the next failure (0: none has failed)
  std::string error_;
  double iterationCost(int columns, Eigen::Index hessian_nonzeros) const;
};

}  // namespace softafford::pd
