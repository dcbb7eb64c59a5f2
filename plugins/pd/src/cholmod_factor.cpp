#include "cholmod_factor.hpp"

#include "softafford/serial_linear_algebra.hpp"
#include "triangular_solve.hpp"

#include <cstring>
#include <stdexcept>

namespace softafford::pd {

namespace {
void quietCommon(cholmod_common& c) {
  cholmod_start(&c);
  c.print = 0;
  // Supernodal where the factor is dense enough to pay for BLAS-3 (CHOLMOD's flop-per-entry
  // switch), simplicial otherwise. Fast with an optimised BLAS (OpenBLAS' OpenMP build,
  // installed by scripts/install-deps: thread-safe when solves run on several threads at
  // once, unlike its serial build); the reference BLAS makes supernodal factors ~3x slower.
  c.supernodal = CHOLMOD_AUTO;
  c.supernodal_switch = 150;  // 2D Hessians (~60 flops per entry) are faster simplicial
  // LL' also for simplicial factors: CHOLMOD's simplicial LDL' accepts negative pivots, so an
  // indefinite matrix would pass as "factorised" and then fail as a preconditioner.
  c.final_ll = 1;
  c.error_handler = nullptr;
}

// A compressed sparse matrix (column-major, or row-major read as its transpose) as a
// symmetric CHOLMOD matrix of which the lower triangle is read.
template <class Sparse>
cholmod_sparse viewLower(const Sparse& A) {
  cholmod_sparse s;
  std::memset(&s, 0, sizeof(s));
  s.nrow = static_cast<size_t>(A.rows());
  s.ncol = static_cast<size_t>(A.cols());
  s.nzmax = static_cast<size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.x = const_cast<double*>(A.valuePtr());
  s.nz = nullptr;
  s.stype = -1;  // symmetric, lower triangle stored (upper entries are ignored)
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}
}  // namespace

CholmodFactor::Workspace::Workspace() {
  quietCommon(common_);
}

CholmodFactor::Workspace::~Workspace() {
  cholmod_free_dense(&X_, &common_);
  cholmod_free_dense(&Y_, &common_);
  cholmod_free_dense(&E_, &common_);
  cholmod_finish(&common_);
}

CholmodFactor::CholmodFactor() {
  quietCommon(common_);
}

CholmodFactor::~CholmodFactor() {
  shared_workspace_.reset();
  release();
  cholmod_finish(&common_);
}

void CholmodFactor::release() {
  if (factor_) cholmod_free_factor(&factor_, &common_);
  factor_ = nullptr;
  rows_ = 0;
  numeric_ = false;
}

bool CholmodFactor::factorize(const Eigen::SparseMatrix<double>& A) {
  if (A.rows() != A.cols()) {
    release();
    error_ = "matrix is not square";
    return false;
  }
  Eigen::SparseMatrix<double> compressed = A;
  compressed.makeCompressed();
  cholmod_sparse view = viewLower(compressed);
  return factorizeView(view, false);
}

bool CholmodFactor::factorizeSymmetric(const Eigen::SparseMatrix<double, Eigen::RowMajor>& A,
                                       bool same_pattern) {
  if (A.rows() != A.cols() || !A.isCompressed()) {
    release();
    error_ = "matrix is not square and compressed";
    return false;
  }
  cholmod_sparse view = viewLower(A);
  return factorizeView(view, same_pattern);
}

bool CholmodFactor::factorizeView(cholmod_sparse& view, bool reuse_analysis) {
  error_.clear();
  numeric_ = false;
  const SerialLinearAlgebra serial;
  const bool reuse = reuse_analysis && factor_ && factor_->n == view.nrow;
  if (!reuse) release();
  if (view.nrow == 0) {
    rows_ = 0;
    numeric_ = true;
    return true;
  }
  if (!reuse) {
    factor_ = cholmod_analyze(&view, &common_);
    if (!factor_) {
      error_ = "CHOLMOD analysis failed (status " + std::to_string(common_.status) + ")";
      return false;
    }
  }
  cholmod_factorize(&view, factor_, &common_);
  if (common_.status == CHOLMOD_NOT_POSDEF || factor_->minor < factor_->n) {
    // The symbolic analysis stays valid for the next matrix of the same pattern.
    error_ = "matrix is not positive definite (CHOLMOD stopped at column " +
             std::to_string(factor_->minor) + " of " + std::to_string(factor_->n) + ")";
    return false;
  }
  if (common_.status < CHOLMOD_OK) {
    error_ = "CHOLMOD factorisation failed (status " + std::to_string(common_.status) + ")";
    release();
    return false;
  }
  rows_ = static_cast<int>(view.nrow);
  numeric_ = true;
  factor_nonzeros_ = common_.lnz;
  factor_flops_ = common_.fl;
  makeSingleCopy();
  return true;
}

void CholmodFactor::setSinglePrecisionSolves(bool on) {
  if (on == single_precision_ && (!on || !single_.empty())) return;
  single_precision_ = on;
  makeSingleCopy();
}

void CholmodFactor::makeSingleCopy() {
  single_.clear();
  if (!single_precision_ || !valid() || factor_->xtype != CHOLMOD_REAL) return;
  const size_t count = factor_->is_super ? factor_->xsize : factor_->nzmax;
  const double* x = static_cast<const double*>(factor_->x);
  single_.assign(x, x + count);
}

void CholmodFactor::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                          Workspace* workspace) const {
  solve(B, X, workspace, elementSimdPath());
}

void CholmodFactor::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X, Workspace* workspace,
                          SimdPath path) const {
  if (B.rows() != rows_) throw std::logic_error("CholmodFactor::solve: size mismatch");
  X.resize(B.rows(), B.cols());
  if (rows_ == 0 || B.cols() == 0) return;
  if (!valid()) throw std::logic_error("CholmodFactor::solve: no factor");
  if (!workspace) {
    if (!shared_workspace_) shared_workspace_ = std::make_unique<Workspace>();
    workspace = shared_workspace_.get();
  }
  if (path != SimdPath::Off && factor_->is_ll && factor_->xtype == CHOLMOD_REAL &&
      factor_->itype == CHOLMOD_INT) {
    CholeskyView view;
    view.n = rows_;
    view.perm = static_cast<const int*>(factor_->Perm);
    view.x = static_cast<const double*>(factor_->x);
    if (single_precision_ && !single_.empty()) view.x_single = single_.data();
    if (factor_->is_super) {
      view.supernodes = static_cast<int>(factor_->nsuper);
      view.super = static_cast<const int*>(factor_->super);
      view.pi = static_cast<const int*>(factor_->pi);
      view.px = static_cast<const int*>(factor_->px);
      view.s = static_cast<const int*>(factor_->s);
    } else {
      view.p = static_cast<const int*>(factor_->p);
      view.i = static_cast<const int*>(factor_->i);
      view.nz = static_cast<const int*>(factor_->nz);
    }
    choleskySolve(path, view, static_cast<int>(B.cols()), B.data(), static_cast<int>(B.rows()),
                  X.data(), static_cast<int>(X.rows()), workspace->rows_);
    return;
  }
  const SerialLinearAlgebra serial;
  cholmod_dense b;
  std::memset(&b, 0, sizeof(b));
  b.nrow = static_cast<size_t>(B.rows());
  b.ncol = static_cast<size_t>(B.cols());
  b.nzmax = b.nrow * b.ncol;
  b.d = b.nrow;
  b.x = const_cast<double*>(B.data());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(CHOLMOD_A, factor_, &b, nullptr, &workspace->X_, nullptr, &workspace->Y_,
                      &workspace->E_, &workspace->common_))
    throw std::runtime_error("CHOLMOD solve failed");
  std::memcpy(X.data(), workspace->X_->x, sizeof(double) * b.nzmax);
}

}  // namespace softafford::pd
