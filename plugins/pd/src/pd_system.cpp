#include "pd_system.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "softafford/config_error.hpp"

namespace softafford::pd {

namespace {
using Triplet = Eigen::Triplet<double>;

// Rows [0, rows) of S * D for D in row-major storage (C columns): each row's C sums are kept
// in registers over the row's nonzeros (in storage order, as the generic loop below).
template <int C>
void sparseRowsTimesDense(const int* outer, const int* inner, const double* values, Index rows,
                          const double* src, double* dst, int threads) {
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1 && rows * C >= 16384)
  for (Index r = 0; r < rows; ++r) {
    double sum[C] = {};
    for (int k = outer[r]; k < outer[r + 1]; ++k) {
      const double v = values[k];
      const double* x = src + static_cast<Index>(inner[k]) * C;
      for (int c = 0; c < C; ++c) sum[c] += v * x[c];
    }
    double* y = dst + r * C;
    for (int c = 0; c < C; ++c) y[c] = sum[c];
  }
}

template <int... Cs>
bool sparseRowsTimesDenseFixed(std::integer_sequence<int, Cs...>, int cols, const int* outer,
                               const int* inner, const double* values, Index rows,
                               const double* src, double* dst, int threads) {
  return ((cols == Cs + 1 &&
           (sparseRowsTimesDense<Cs + 1>(outer, inner, values, rows, src, dst, threads), true)) ||
          ...);
}

// out = S * D for a row-major sparse S, rows in parallel. D is copied to row-major storage so
// that every nonzero updates the columns of one contiguous row.
void sparseTimesDense(const Eigen::SparseMatrix<double, Eigen::RowMajor>& S,
                      const Eigen::MatrixXd& D, Eigen::MatrixXd& out, int threads) {
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajorMatrix Drm = D;
  RowMajorMatrix result(S.rows(), D.cols());
  const int* outer = S.outerIndexPtr();
  const int* inner = S.innerIndexPtr();
  const double* values = S.valuePtr();
  const Index rows = S.rows(), cols = D.cols();
  const double* src = Drm.data();
  double* dst = result.data();
  // Up to 12 columns (the Jacobian's 2 d l, the warm start's two guesses of them) with the
  // column count known at compile time.
  if (!sparseRowsTimesDenseFixed(std::make_integer_sequence<int, 12>{}, static_cast<int>(cols),
                                 outer, inner, values, rows, src, dst, threads)) {
#pragma omp parallel for num_threads(threads) \
    schedule(static) if (threads > 1 && rows * cols >= 16384)
    for (Index r = 0; r < rows; ++r) {
      double* y = dst + r * cols;
      for (Index c = 0; c < cols; ++c) y[c] = 0.0;
      for (int k = outer[r]; k < outer[r + 1]; ++k) {
        const double v = values[k];
        const double* x = src + static_cast<Index>(inner[k]) * cols;
        for (Index c = 0; c < cols; ++c) y[c] += v * x[c];
      }
    }
  }
  out = result;
}
}  // namespace

PdSystem::PdSystem(int dimension, int node_count, std::vector<ConstraintGroup> groups,
                   Vector node_mass, double dt, Vector gravity, int threads)
    : d_(dimension),
      n_(node_count),
      groups_(std::move(groups)),
      mass_(std::move(node_mass)),
      dt_(dt),
      gravity_(std::move(gravity)),
      threads_(std::max(1, threads)) {
  if (gravity_.size() != d_) gravity_ = Vector::Zero(d_);
  int offset = 0;
  for (const ConstraintGroup& g : groups_) {
    group_row_offset_.push_back(offset);
    offset += g.count() * g.cols;
  }
  projection_rows_ = offset;
  buildConstantMatrices();
  setBoundary({}, {});
}

void PdSystem::buildConstantMatrices() {
  std::vector<Triplet> lap, proj;
  for (size_t gi = 0; gi < groups_.size(); ++gi) {
    const ConstraintGroup& g = groups_[gi];
    const int NN = g.nodes_per, K = g.cols;
    for (int i = 0; i < g.count(); ++i) {
      const Eigen::Map<const Eigen::MatrixXd> G(g.gOf(i), NN, K);
      const Eigen::MatrixXd GGt = g.weight[i] * G * G.transpose();
      const int* nodes = g.nodesOf(i);
      for (int a = 0; a < NN; ++a) {
        for (int b = 0; b < NN; ++b) lap.emplace_back(nodes[a], nodes[b], GGt(a, b));
        for (int c = 0; c < K; ++c)
          proj.emplace_back(nodes[a], group_row_offset_[gi] + i * K + c, g.weight[i] * G(a, c));
      }
    }
  }
  laplacian_.resize(n_, n_);
  laplacian_.setFromTriplets(lap.begin(), lap.end());
  Eigen::SparseMatrix<double> mass(n_, n_);
  std::vector<Triplet> diag;
  for (int i = 0; i < n_; ++i) diag.emplace_back(i, i, mass_(i) / (dt_ * dt_));
  mass.setFromTriplets(diag.begin(), diag.end());
  step_full_ = laplacian_ + mass;
  projection_map_.resize(n_, projection_rows_);
  projection_map_.setFromTriplets(proj.begin(), proj.end());
}

const Eigen::SparseMatrix<double>& PdSystem::fullMatrix(SystemMode mode) const {
  return mode == SystemMode::Step ? step_full_ : laplacian_;
}

void PdSystem::setBoundary(const std::vector<int>& fixed, const std::vector<int>& contacts) {
  assembled_at_.resize(0, 0);  // the Hessian's pattern and coupling change
  prescribed_.assign(n_, 0);
  contact_index_.assign(n_, -1);
  for (int f : fixed) prescribed_[f] = 1;
  contact_nodes_ = contacts;
  for (size_t j = 0; j < contacts.size(); ++j) {
    prescribed_[contacts[j]] = 1;
    contact_index_[contacts[j]] = static_cast<int>(j);
  }
  free_nodes_.clear();
  free_index_.assign(n_, -1);
  for (int i = 0; i < n_; ++i)
    if (!prescribed_[i]) {
      free_index_[i] = static_cast<int>(free_nodes_.size());
      free_nodes_.push_back(i);
    }
  // Reduced step matrix.
  auto reduced = [&](const Eigen::SparseMatrix<double>& A) {
    std::vector<Triplet> t;
    for (int c = 0; c < A.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) {
        const int fr = free_index_[it.row()], fc = free_index_[it.col()];
        if (fr >= 0 && fc >= 0 && fr >= fc) t.emplace_back(fr, fc, it.value());
      }
    Eigen::SparseMatrix<double> R(freeCount(), freeCount());
    R.setFromTriplets(t.begin(), t.end());
    return R;
  };
  if (!step_factor_.factorize(reduced(step_full_))) {
    const double min_inertia = n_ > 0 ? mass_.minCoeff() / (dt_ * dt_) : 0.0;
    const double max_stiffness = n_ > 0 ? Vector(laplacian_.diagonal()).maxCoeff() : 0.0;
    throw StepMatrixError("pd: the PD step matrix cannot be factorised: " + step_factor_.error(),
                          min_inertia, max_stiffness);
  }
  static_error_.clear();
  // Without inertia every connected part of the mesh needs a prescribed node; CHOLMOD may not
  // detect the (numerically) singular Laplacian otherwise.
  std::vector<int> parent(n_);
  for (int i = 0; i < n_; ++i) parent[i] = i;
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const ConstraintGroup& g : groups_)
    for (int i = 0; i < g.count(); ++i) {
      const int* nodes = g.nodesOf(i);
      for (int a = 1; a < g.nodes_per; ++a) parent[root(nodes[a])] = root(nodes[0]);
    }
  std::vector<char> anchored(n_, 0);
  for (int i = 0; i < n_; ++i)
    if (prescribed_[i]) anchored[root(i)] = 1;
  for (int node : free_nodes_)
    if (!anchored[root(node)]) {
      static_error_ = "the part of the mesh containing node " + std::to_string(node) +
                      " has no fixed or contact node";
      break;
    }
  if (static_error_.empty() && !static_factor_.factorize(reduced(laplacian_)))
    static_error_ = static_factor_.error();
  buildHessianPattern();
}

const CholmodFactor& PdSystem::factor(SystemMode mode) {
  if (mode == SystemMode::Step) return step_factor_;
  if (!static_error_.empty())
    throw RuntimeFault(
        "pd: quasi-static equilibrium is undetermined: the PD stiffness matrix with the fixed "
        "and contact nodes removed is singular (every connected part of the mesh needs a "
        "fixed or contact node): " +
        static_error_);
  return static_factor_;
}

void PdSystem::buildHessianPattern() {
  const int nf = freeCount(), d = d_;
  // Block pattern of free nodes sharing a constraint (plus the diagonal).
  std::vector<Triplet> blocks;
  for (int f = 0; f < nf; ++f) blocks.emplace_back(f, f, 1.0);
  for (const ConstraintGroup& g : groups_)
    for (int i = 0; i < g.count(); ++i) {
      const int* nodes = g.nodesOf(i);
      for (int a = 0; a < g.nodes_per; ++a)
        for (int b = 0; b < g.nodes_per; ++b) {
          const int fa = free_index_[nodes[a]], fb = free_index_[nodes[b]];
          if (fa >= 0 && fb >= 0) blocks.emplace_back(fa, fb, 1.0);
        }
    }
  Eigen::SparseMatrix<double, Eigen::RowMajor> pattern(nf, nf);
  pattern.setFromTriplets(blocks.begin(), blocks.end());
  pattern.makeCompressed();
  auto blockPosition = [&](int fa, int fb) {
    const int* begin = pattern.innerIndexPtr() + pattern.outerIndexPtr()[fa];
    const int* end = pattern.innerIndexPtr() + pattern.outerIndexPtr()[fa + 1];
    const int* it = std::lower_bound(begin, end, fb);
    return static_cast<int>(it - begin) * d;
  };
  // Dof-level CSR with the same ordering.
  std::vector<Triplet> dofs;
  dofs.reserve(static_cast<size_t>(pattern.nonZeros()) * d * d);
  for (int fa = 0; fa < nf; ++fa)
    for (int k = pattern.outerIndexPtr()[fa]; k < pattern.outerIndexPtr()[fa + 1]; ++k) {
      const int fb = pattern.innerIndexPtr()[k];
      for (int r = 0; r < d; ++r)
        for (int j = 0; j < d; ++j) dofs.emplace_back(d * fa + r, d * fb + j, 0.0);
    }
  hessian_.H.resize(d * nf, d * nf);
  hessian_.H.setFromTriplets(dofs.begin(), dofs.end());
  hessian_.H.makeCompressed();
  const int* outer = hessian_.H.outerIndexPtr();

  // Constant parts: (A (x) I)_ff for both modes, and -L_fc (x) I.
  auto constantValues = [&](const Eigen::SparseMatrix<double>& A) {
    Vector values = Vector::Zero(hessian_.H.nonZeros());
    for (int c = 0; c < A.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) {
        const int fa = free_index_[it.row()], fb = free_index_[it.col()];
        if (fa < 0 || fb < 0) continue;
        const int p = blockPosition(fa, fb);
        for (int r = 0; r < d; ++r) values[outer[d * fa + r] + p + r] += it.value();
      }
    return values;
  };
  constant_values_step_ = constantValues(step_full_);
  constant_values_static_ = constantValues(laplacian_);
  const int l = contactCount();
  coupling_constant_.setZero(d * nf, d * l);
  for (int c = 0; c < laplacian_.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(laplacian_, c); it; ++it) {
      const int fa = free_index_[it.row()], j = contact_index_[it.col()];
      if (fa < 0 || j < 0) continue;
      for (int r = 0; r < d; ++r) coupling_constant_(d * fa + r, d * j + r) -= it.value();
    }

  // Positions of element blocks, and colours for a race-free parallel scatter.
  pair_position_.assign(groups_.size(), {});
  colours_.assign(groups_.size(), {});
  in_order_.assign(groups_.size(), {});
  for (size_t gi = 0; gi < groups_.size(); ++gi) {
    const ConstraintGroup& g = groups_[gi];
    const int NN = g.nodes_per;
    pair_position_[gi].assign(static_cast<size_t>(g.count()) * NN * NN, -1);
    for (int i = 0; i < g.count(); ++i) {
      const int* nodes = g.nodesOf(i);
      for (int a = 0; a < NN; ++a) {
        const int fa = free_index_[nodes[a]];
        if (fa < 0) continue;
        for (int b = 0; b < NN; ++b) {
          const int fb = free_index_[nodes[b]];
          if (fb >= 0)
            pair_position_[gi][(static_cast<size_t>(i) * NN + a) * NN + b] =
                outer[d * fa] + blockPosition(fa, fb);
        }
      }
    }
    colours_[gi] = colourByNodes(g, n_);
    in_order_[gi].resize(static_cast<size_t>(g.count()));
    std::iota(in_order_[gi].begin(), in_order_[gi].end(), 0);
  }
}

double PdSystem::project(const Eigen::MatrixXd& X, Eigen::MatrixXd* Pstack) {
  if (Pstack) Pstack->resize(projection_rows_, d_);
  double energy = 0.0;
  for (size_t gi = 0; gi < groups_.size(); ++gi)
    energy += projectGroup(groups_[gi], X, Pstack, group_row_offset_[gi], threads_);
  return energy;
}

double PdSystem::objective(SystemMode mode, const Eigen::MatrixXd& X, const Eigen::MatrixXd* Y,
                           Eigen::MatrixXd* Pstack) {
  double value = project(X, Pstack);
  for (int node : free_nodes_) {
    if (mode == SystemMode::Step) {
      value += 0.5 * mass_(node) / (dt_ * dt_) * (X.row(node) - Y->row(node)).squaredNorm();
    } else {
      value -= mass_(node) * X.row(node).dot(gravity_.transpose());
    }
  }
  return value;
}

Eigen::MatrixXd PdSystem::globalRhs(SystemMode mode, const Eigen::MatrixXd& X,
                                    const Eigen::MatrixXd* Y, const Eigen::MatrixXd& Pstack) const {
  Eigen::MatrixXd rhs;
  sparseTimesDense(projection_map_, Pstack, rhs, threads_);
  for (int node : free_nodes_) {
    if (mode == SystemMode::Step) {
      rhs.row(node) += (mass_(node) / (dt_ * dt_)) * Y->row(node);
    } else {
      rhs.row(node) += mass_(node) * gravity_.transpose();
    }
  }
  if (static_cast<int>(free_nodes_.size()) < n_) {
    Eigen::MatrixXd prescribed = X;
    for (int node : free_nodes_) prescribed.row(node).setZero();
    rhs -= laplacian_ * prescribed;  // mass is diagonal: no coupling term
  }
  return rhs;
}

void PdSystem::globalSolve(SystemMode mode, const Eigen::MatrixXd& rhs, Eigen::MatrixXd& X) {
  const int nf = freeCount();
  Eigen::MatrixXd b(nf, d_), x;
  for (int f = 0; f < nf; ++f) b.row(f) = rhs.row(free_nodes_[f]);
  factor(mode).solve(b, x);
  for (int f = 0; f < nf; ++f) X.row(free_nodes_[f]) = x.row(f);
}

Vector PdSystem::gradient(SystemMode mode, const Eigen::MatrixXd& X, const Eigen::MatrixXd* Y,
                          const Eigen::MatrixXd& Pstack) const {
  Eigen::MatrixXd elastic_rhs;
  sparseTimesDense(projection_map_, Pstack, elastic_rhs, threads_);
  const Eigen::MatrixXd LX = laplacian_ * X;
  Vector g(d_ * freeCount());
  for (int f = 0; f < freeCount(); ++f) {
    const int node = free_nodes_[f];
    Eigen::RowVectorXd row = LX.row(node) - elastic_rhs.row(node);
    if (mode == SystemMode::Step) {
      row += (mass_(node) / (dt_ * dt_)) * (X.row(node) - Y->row(node));
    } else {
      row -= mass_(node) * gravity_.transpose();
    }
    g.segment(d_ * f, d_) = row.transpose();
  }
  return g;
}

Eigen::MatrixXd PdSystem::elasticGradient(const Eigen::MatrixXd& X,
                                          const Eigen::MatrixXd& Pstack) const {
  Eigen::MatrixXd elastic_rhs;
  sparseTimesDense(projection_map_, Pstack, elastic_rhs, threads_);
  return laplacian_ * X - elastic_rhs;
}

template <int D, int NN>
void PdSystem::scatterCorrection(const int* nodes, const int* offsets, const double* Hv,
                                 double* values, Eigen::MatrixXd& B) const {
  constexpr int ND = NN * D;
  const int* outer = hessian_.H.outerIndexPtr();
  for (int a = 0; a < NN; ++a) {
    const int fa = free_index_[nodes[a]];
    if (fa < 0) continue;
    const int stride = outer[D * fa + 1] - outer[D * fa];  // the D rows of a node: same pattern
    for (int b = 0; b < NN; ++b) {
      const int p = offsets[a * NN + b];
      if (p >= 0) {
        for (int r = 0; r < D; ++r) {
          double* row = values + p + r * stride;
          const double* src = Hv + (a * D + r) * ND + b * D;
          for (int j = 0; j < D; ++j) row[j] -= src[j];
        }
      } else if (const int jc = contact_index_[nodes[b]]; jc >= 0) {
        for (int r = 0; r < D; ++r)
          for (int j = 0; j < D; ++j) B(D * fa + r, D * jc + j) += Hv[(a * D + r) * ND + b * D + j];
      }
    }
  }
}

const PdHessian& PdSystem::assembleHessian(SystemMode mode, const Eigen::MatrixXd& X) {
  // A Jacobian and a VJP at the same state (the usual MPC call pair) share one assembly.
  if (assembled_mode_ == mode && assembled_at_.rows() == X.rows() &&
      assembled_at_.cols() == X.cols() && assembled_at_ == X)
    return hessian_;
  assembled_mode_ = mode;
  assembled_at_ = X;
  const Vector& constant =
      mode == SystemMode::Step ? constant_values_step_ : constant_values_static_;
  std::copy(constant.data(), constant.data() + constant.size(), hessian_.H.valuePtr());
  hessian_.B = coupling_constant_;
  double* values = hessian_.H.valuePtr();
  const int d = d_;
  for (size_t gi = 0; gi < groups_.size(); ++gi) {
    ConstraintGroup& g = groups_[gi];
    if (g.isQuadratic()) continue;
    const int NN = g.nodes_per;
    const std::vector<int>& positions = pair_position_[gi];
    // Scatters Hvar_i into H_ff (subtracted) and into B = -H_fc E (added); elements of one
    // colour share no node, so their scatters never touch the same entries.
    const CorrectionSink scatter = [&](int i, const double* Hv) {
      const int* offsets = positions.data() + static_cast<size_t>(i) * NN * NN;
      if (d == 3 && NN == 4) {
        scatterCorrection<3, 4>(g.nodesOf(i), offsets, Hv, values, hessian_.B);
      } else if (d == 3 && NN == 3) {
        scatterCorrection<3, 3>(g.nodesOf(i), offsets, Hv, values, hessian_.B);
      } else {
        scatterCorrection<2, 3>(g.nodesOf(i), offsets, Hv, values, hessian_.B);
      }
    };
    if (threads_ == 1) {
      // One thread: no race to avoid, so the elements go in index order, whose neighbours
      // share nodes and hence the cache lines of H they scatter into.
      hessianCorrections(g, X, in_order_[gi], 1, scatter);
    } else {
      for (const std::vector<int>& colour : colours_[gi])
        hessianCorrections(g, X, colour, threads_, scatter);
    }
  }
  return hessian_;
}

Eigen::MatrixXd PdSystem::contactHessian(SystemMode mode, const Eigen::MatrixXd& X) {
  const int d = d_, l = contactCount();
  Eigen::MatrixXd Hcc = Eigen::MatrixXd::Zero(d * l, d * l);
  const Eigen::SparseMatrix<double>& A = fullMatrix(mode);
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) {
      const int a = contact_index_[it.row()], b = contact_index_[it.col()];
      if (a < 0 || b < 0) continue;
      for (int r = 0; r < d; ++r) Hcc(d * a + r, d * b + r) += it.value();
    }
  for (size_t gi = 0; gi < groups_.size(); ++gi) {
    ConstraintGroup& g = groups_[gi];
    if (g.isQuadratic()) continue;
    const int NN = g.nodes_per, ND = NN * d;
    // Elements of one colour share no node, so no two write the same (contact, contact) block.
    const CorrectionSink scatter = [&](int i, const double* Hv) {
      const int* nodes = g.nodesOf(i);
      for (int a = 0; a < NN; ++a) {
        const int ca = contact_index_[nodes[a]];
        if (ca < 0) continue;
        for (int b = 0; b < NN; ++b) {
          const int cb = contact_index_[nodes[b]];
          if (cb < 0) continue;
          for (int r = 0; r < d; ++r)
            for (int j = 0; j < d; ++j)
              Hcc(d * ca + r, d * cb + j) -= Hv[(a * d + r) * ND + b * d + j];
        }
      }
    };
    for (const std::vector<int>& colour : colours_[gi])
      hessianCorrections(g, X, colour, threads_, scatter);
  }
  return Hcc;
}

void PdSystem::multiplyHessian(const Eigen::MatrixXd& x, Eigen::MatrixXd& y) const {
  sparseTimesDense(hessian_.H, x, y, omp_in_parallel() ? 1 : threads_);
}

void PdSystem::applyPreconditioner(SystemMode mode, const Eigen::MatrixXd& r, Eigen::MatrixXd& z,
                                   CholmodFactor::Workspace* workspace) {
  const int nf = freeCount(), d = d_;
  const Index cols = r.cols();
  Eigen::MatrixXd R(nf, d * cols), Z;
  for (Index c = 0; c < cols; ++c)
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < d; ++k) R(f, c * d + k) = r(d * f + k, c);
  factor(mode).solve(R, Z, workspace);
  z.resize(r.rows(), cols);
  for (Index c = 0; c < cols; ++c)
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < d; ++k) z(d * f + k, c) = Z(f, c * d + k);
}

Vector PdSystem::gatherFree(const Eigen::MatrixXd& X) const {
  Vector dofs(d_ * freeCount());
  for (int f = 0; f < freeCount(); ++f)
    dofs.segment(d_ * f, d_) = X.row(free_nodes_[f]).transpose();
  return dofs;
}

void PdSystem::scatterFree(const Vector& dofs, Eigen::MatrixXd& X) const {
  for (int f = 0; f < freeCount(); ++f)
    X.row(free_nodes_[f]) = dofs.segment(d_ * f, d_).transpose();
}

void PdSystem::addToFree(const Vector& dofs, double scale, Eigen::MatrixXd& X) const {
  for (int f = 0; f < freeCount(); ++f)
    X.row(free_nodes_[f]) += scale * dofs.segment(d_ * f, d_).transpose();
}

}  // namespace softafford::pd
