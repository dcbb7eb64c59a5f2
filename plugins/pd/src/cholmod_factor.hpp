// A sparse Cholesky factorisation (CHOLMOD) of a symmetric positive definite matrix, factored
// once and solved many times, possibly from several threads at once (each with its own
// Workspace: CHOLMOD is thread-safe with one cholmod_common per thread; the factor is only
// read while solving). CHOLMOD and its BLAS run on the calling thread.
#pragma once

#include <cholmod.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "simd_path.hpp"

namespace softafford::pd {

class CholmodFactor {
 public:
  /// Per-thread solve buffers.
  class Workspace {
   public:
    Workspace();
    ~Workspace();
    Workspace(const Workspace&) = delete;
    Workspace& operator=(const Workspace&) = delete;

   private:
    friend class CholmodFactor;
    cholmod_common common_;
    cholmod_dense* X_ = nullptr;
    cholmod_dense* Y_ = nullptr;
    cholmod_dense* E_ = nullptr;
    std::vector<double> rows_;  ///< the right-hand sides row-major (triangular_solve.hpp)
  };

  CholmodFactor();
  ~CholmodFactor();
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  /// Analyses and factorises A (symmetric; only the lower triangle is read). Returns false
  /// (and sets error()) if A is not positive definite or CHOLMOD fails.
  bool factorize(const Eigen::SparseMatrix<double>& A);
  /// Factorises the symmetric A given in row-major storage (read as its transpose, which is
  /// A; only one triangle is used). With `same_pattern` the previous analysis (fill-reducing
  /// ordering, symbolic factor) is reused, so only the numeric factorisation is done: A must
  /// then have the sparsity pattern of the matrix analysed before.
  bool factorizeSymmetric(const Eigen::SparseMatrix<double, Eigen::RowMajor>& A, bool same_pattern);
  /// Frees the factor (valid() is then false).
  void clear() { release(); }
  bool valid() const { return factor_ != nullptr && numeric_; }
  /// True if the factor is supernodal (CHOLMOD chose it: dense enough for BLAS-3), false if
  /// simplicial or absent.
  bool supernodal() const { return valid() && factor_->is_super; }
  int rows() const { return rows_; }
  /// Entries of the factor L and floating-point operations of its last numeric
  /// factorisation (CHOLMOD's counts; 0 before the first).
  double factorNonzeros() const { return factor_nonzeros_; }
  double factorFlops() const { return factor_flops_; }
  const std::string& error() const { return error_; }

  /// X = A^{-1} B for a dense B (rows() x m). `workspace` may be null (a shared one is used:
  /// then not thread-safe). Uses the triangular solves of triangular_solve.hpp on the
  /// elementSimdPath(), or CHOLMOD's own solve (dtrsm/dgemm per supernode) if that is Off.
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X, Workspace* workspace = nullptr) const;
  /// With `on`, the solves (not on path Off) read a single-precision copy of L, made after
  /// each factorisation: half the memory traffic, a preconditioner accurate to ~1e-7
  /// relative (the right-hand sides and the arithmetic stay double). Off by default.
  void setSinglePrecisionSolves(bool on);
  bool singlePrecisionSolves() const { return single_precision_; }
  /// The same on the given path (Off: CHOLMOD's solve). For tests and benchmarks.
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X, Workspace* workspace,
             SimdPath path) const;

 private:
  void release();
  bool factorizeView(cholmod_sparse& view, bool reuse_analysis);
  mutable cholmod_common common_;
  cholmod_factor* factor_ = nullptr;
  mutable std::unique_ptr<Workspace> shared_workspace_;
  int rows_ = 0;
  double factor_nonzeros_ = 0.0, factor_flops_ = 0.0;
  bool numeric_ = false;  ///< the numeric factorisation succeeded
  bool single_precision_ = false;
  std::vector<float> single_;  ///< L's values in single precision (setSinglePrecisionSolves)
  void makeSingleCopy();
  std::string error_;
};

}  // namespace softafford::pd
