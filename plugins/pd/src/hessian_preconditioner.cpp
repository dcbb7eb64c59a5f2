#include "hessian_preconditioner.hpp"

#include <algorithm>
#include <atomic>

namespace softafford::pd {

namespace {
std::atomic<double>& singleMinimum() {
  static std::atomic<double> entries{1048576.0};
  return entries;
}
}  // namespace

void HessianPreconditioner::setSinglePrecisionMinimum(double factor_entries) {
  singleMinimum().store(factor_entries);
}

double HessianPreconditioner::singlePrecisionMinimum() {
  return singleMinimum().load();
}

bool HessianPreconditioner::prepare(const Eigen::SparseMatrix<double, Eigen::RowMajor>& H) {
  if (!stale_ && factor_.valid() && factor_.rows() == H.rows()) {
    current_ = false;
    return true;
  }
  if (skip_remaining_ > 0) {
    --skip_remaining_;
    current_ = false;
    return false;  // error_ still names the last failure
  }
  return refresh(H);
}

bool HessianPreconditioner::refresh(const Eigen::SparseMatrix<double, Eigen::RowMajor>& H) {
  const bool ok = factor_.factorizeSymmetric(H, analysed_);
  if (ok) factor_.setSinglePrecisionSolves(factor_.factorNonzeros() >= singlePrecisionMinimum());
  analysed_ = true;
  ++factorizations_;
  stale_ = !ok;
  current_ = ok;
  extra_cost_ = 0.0;
  if (ok) {
    backoff_ = 0;
    error_.clear();
  } else {
    constexpr int kLongestSkip = 32;
    skip_remaining_ = backoff_ = backoff_ == 0 ? 1 : std::min(2 * backoff_, kLongestSkip);
    error_ = factor_.error();
  }
  return ok;
}

double HessianPreconditioner::factorizationCost() const {
  // CHOLMOD's flop count prices a simplicial factorisation (column by column, no BLAS-3) at
  // about a quarter of its time relative to the solves' flops (measured on the 2D Hessians:
  // 2D 1681 renewed its factor every 3.4 cycles, 0.85 of its Jacobian time); a supernodal one
  // runs near the solves' rate per flop (tets: right to ~20 %).
  constexpr double kSimplicialRate = 4.0;
  return factor_.factorFlops() * (factor_.supernodal() ? 1.0 : kSimplicialRate);
}

double HessianPreconditioner::iterationCost(int columns, Eigen::Index hessian_nonzeros) const {
  // One PCG iteration: a forward and a backward triangular solve (2 flops per entry of L each)
  // and one product with H, per column.
  return columns * (4.0 * factor_.factorNonzeros() + 2.0 * static_cast<double>(hessian_nonzeros));
}

int HessianPreconditioner::iterationBudget(int columns, Eigen::Index hessian_nonzeros) const {
  const double per_iteration = std::max(iterationCost(columns, hessian_nonzeros), 1.0);
  return static_cast<int>(std::clamp(factorizationCost() / per_iteration, 8.0, 1e6));
}

void HessianPreconditioner::recordSolve(int iterations, int columns,
                                        Eigen::Index hessian_nonzeros) {
  extra_cost_ += std::max(iterations - 1, 0) * iterationCost(columns, hessian_nonzeros);
  if (extra_cost_ >= factorizationCost()) stale_ = true;
}

void HessianPreconditioner::clear() {
  factor_.clear();
  analysed_ = false;
  stale_ = true;
  extra_cost_ = 0.0;
  current_ = false;
  skip_remaining_ = backoff_ = 0;
  error_.clear();
}

}  // namespace softafford::pd
