#include "cholmod_factor.hpp"

#include <cstring>
#include <stdexcept>

namespace softafford::pd {

namespace {
void quietCommon(cholmod_common& c) {
  cholmod_start(&c);
  c.print = 0;
  // The reference BLAS of this platform makes supernodal solves slow for the sizes used here.
  c.supernodal = CHOLMOD_SIMPLICIAL;
  c.error_handler = nullptr;
}

cholmod_sparse viewLower(const Eigen::SparseMatrix<double>& A) {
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
}

bool CholmodFactor::factorize(const Eigen::SparseMatrix<double>& A) {
  release();
  error_.clear();
  if (A.rows() != A.cols()) {
    error_ = "matrix is not square";
    return false;
  }
  if (A.rows() == 0) {
    rows_ = 0;
    return true;
  }
  Eigen::SparseMatrix<double> compressed = A;
  compressed.makeCompressed();
  cholmod_sparse view = viewLower(compressed);
  factor_ = cholmod_analyze(&view, &common_);
  if (!factor_) {
    error_ = "CHOLMOD analysis failed (status " + std::to_string(common_.status) + ")";
    return false;
  }
  cholmod_factorize(&view, factor_, &common_);
  if (common_.status == CHOLMOD_NOT_POSDEF || factor_->minor < factor_->n) {
    error_ = "matrix is not positive definite (CHOLMOD stopped at column " +
             std::to_string(factor_->minor) + " of " + std::to_string(factor_->n) + ")";
    release();
    return false;
  }
  if (common_.status < CHOLMOD_OK) {
    error_ = "CHOLMOD factorisation failed (status " + std::to_string(common_.status) + ")";
    release();
    return false;
  }
  rows_ = static_cast<int>(A.rows());
  return true;
}

void CholmodFactor::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                          Workspace* workspace) const {
  if (B.rows() != rows_) throw std::logic_error("CholmodFactor::solve: size mismatch");
  X.resize(B.rows(), B.cols());
  if (rows_ == 0 || B.cols() == 0) return;
  if (!factor_) throw std::logic_error("CholmodFactor::solve: no factor");
  if (!workspace) {
    if (!shared_workspace_) shared_workspace_ = std::make_unique<Workspace>();
    workspace = shared_workspace_.get();
  }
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
