#include "constraint_group.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "batched_volume_spectrum3.hpp"
#include "rotation_kernels.hpp"
#include "tet_hessian_blocks.hpp"
#include "tet_stretch_batch.hpp"
#include "volume_spectrum.hpp"

namespace softafford::pd {

bool ConstraintGroup::isQuadratic() const {
  if (kind != ProjectionKind::Bending) return false;
  return std::all_of(rest_norm.begin(), rest_norm.end(), [](double n0) { return n0 == 0.0; });
}

namespace {

// Below this many constraints a parallel region costs more than it saves (and, on a loaded
// machine, a descheduled thread stalls the barrier).
constexpr int kParallelMinimum = 2048;
// The Hessian kernels run one colour at a time (tens to hundreds of elements, each a few
// microseconds), so a smaller batch already pays for a parallel region.
constexpr int kParallelColourMinimum = 64;

// ---- the spectral derivative dP/dF of P(F) = U diag(h) V^T --------------------------------

// csym(i,j) = (h_i - h_j)/(s_i - s_j) (written without cancellation: pairSymmetric),
// canti(i,j) = (h_i + h_j)/(s_i + s_j); thin (3x2) F adds the normal part h_j/s_j.
template <int D, int K>
Eigen::Matrix<double, D * K, D * K> spectralDerivative(const Eigen::Matrix<double, D, K>& U,
                                                       const Eigen::Matrix<double, K, K>& V,
                                                       const VolumeSpectrum<K>& sp,
                                                       const Eigen::Vector3d& normal) {
  Eigen::Matrix<double, D * K, D * K> dP;
  Eigen::Matrix<double, K, K> csym, canti;
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) {
      if (i == j) continue;
      csym(i, j) = pairSymmetric(sp.s(i), sp.s(j), sp.r(i), sp.r(j));
      const double ssum = sp.s(i) + sp.s(j);
      canti(i, j) = (sp.h(i) + sp.h(j)) / (std::abs(ssum) > 1e-12 ? ssum : 1e-12);
    }
  for (int m = 0; m < D; ++m)
    for (int n = 0; n < K; ++n) {
      Eigen::Matrix<double, K, K> M = U.row(m).transpose() * V.row(n);
      Eigen::Matrix<double, K, K> X = Eigen::Matrix<double, K, K>::Zero();
      const Eigen::Matrix<double, K, 1> diag = M.diagonal();
      X.diagonal() = sp.Jh * diag;
      for (int i = 0; i < K; ++i)
        for (int j = i + 1; j < K; ++j) {
          const double sum = (M(i, j) + M(j, i)) * csym(i, j);
          const double diff = (M(i, j) - M(j, i)) * canti(i, j);
          X(i, j) = 0.5 * (sum + diff);
          X(j, i) = 0.5 * (sum - diff);
        }
      Eigen::Matrix<double, D, K> out = U * X * V.transpose();
      if constexpr (D == 3 && K == 2) {
        Eigen::Matrix<double, 1, K> mn = normal(m) * V.row(n);
        for (int j = 0; j < K; ++j) mn(j) *= sp.h(j) / sp.s(j);
        out += normal * (mn * V.transpose());
      }
      for (int r = 0; r < D; ++r)
        for (int c = 0; c < K; ++c) dP(r * K + c, m * K + n) = out(r, c);
    }
  return dP;
}

// ---- per-shape kernels --------------------------------------------------------------------

template <int D, int K>
struct Kernel {
  using MatF = Eigen::Matrix<double, D, K>;
  using MatDP = Eigen::Matrix<double, D * K, D * K>;

  static double product(const MatF& F) {
    if constexpr (D == K) {
      return F.determinant();
    } else {
      return std::sqrt(std::max((F.transpose() * F).determinant(), 0.0));
    }
  }

  // Rotation (ARAP) projection and its derivative. `known` (3x3 only, optional): the polar
  // rotation of F, if already computed (then `warm` is not used).
  static MatF rotation(const MatF& F, Eigen::Quaterniond* warm, MatDP* dP,
                       const MatF* known = nullptr) {
    if constexpr (D == 2 && K == 2) {
      double trace = 0.0;
      const Mat2 R = polarRotation2(F, &trace);
      if (dP) {
        Eigen::Matrix<double, 1, 4> B;
        for (int m = 0; m < 2; ++m) {
          B(m * 2 + 0) = R(m, 1);
          B(m * 2 + 1) = -R(m, 0);
        }
        *dP = B.transpose() * B / std::max(trace, 1e-12);
      }
      return R;
    } else if constexpr (D == 3 && K == 3) {
      Eigen::Quaterniond local = Eigen::Quaterniond::Identity();
      Eigen::Quaterniond& q = warm ? *warm : local;
      const Mat3 R = known ? *known : polarRotation3(F, q);
      if (dP) {
        const Mat3 X = R.transpose() * F;
        const Mat3 S = 0.5 * (X + X.transpose());
        const Mat3 Hm = S.trace() * Mat3::Identity() - S;
        Mat3 Minv = Hm.inverse();
        if (!Minv.allFinite()) Minv.setZero();
        Eigen::Matrix<double, 3, 9> B;
        for (int m = 0; m < 3; ++m)
          for (int n = 0; n < 3; ++n)
            B.col(m * 3 + n) = Eigen::Vector3d::Unit(n).cross(R.row(m).transpose());
        // Coefficient-wise: Eigen would send a 9x3 by 3x9 product to its blocked GEMM.
        const Eigen::Matrix<double, 3, 9> MB = Minv * B;
        *dP = B.transpose().lazyProduct(MB);
      }
      return R;
    } else {
      static_assert(D == 3 && K == 2);
      Mat32 R;
      Eigen::Vector3d normal;
      polarRotation32(F, R, normal);
      if (dP) {
        const Mat2 X = R.transpose() * F;
        const Mat2 S = 0.5 * (X + X.transpose());
        const double trace = std::max(S.trace(), 1e-12);
        Eigen::Matrix<double, 1, 6> B;
        for (int m = 0; m < 3; ++m) {
          B(m * 2 + 0) = R(m, 1);
          B(m * 2 + 1) = -R(m, 0);
        }
        *dP = B.transpose() * B / trace;
        Mat2 Sinv = S.inverse();
        if (!Sinv.allFinite()) Sinv.setZero();
        for (int m = 0; m < 3; ++m)
          for (int n = 0; n < 2; ++n)
            for (int m2 = 0; m2 < 3; ++m2)
              for (int n2 = 0; n2 < 2; ++n2)
                (*dP)(m * 2 + n, m2 * 2 + n2) += normal(m) * normal(m2) * Sinv(n, n2);
      }
      return R;
    }
  }

  // `rotation` (2x2 and 3x3, optional): the polar rotation of F, if already known; `known_svd`
  // (3x3 only, optional, given with `rotation`): F's signed SVD, if already known.
  static MatF volume(const MatF& F, double lo, double hi, Eigen::Quaterniond* warm,
                     Eigen::Quaterniond* warm_eigen, MatDP* dP, const MatF* rotation = nullptr,
                     const Svd3* known_svd = nullptr, const double* known_h = nullptr) {
    const double p = product(F);
    // Inside a band the projection is the identity; an equality (lo == hi) always uses the
    // manifold projection, whose derivative on the manifold is the tangent projector.
    if (lo < hi && p >= lo && p <= hi) {
      if (dP) dP->setIdentity();
      return F;
    }
    Eigen::Matrix<double, D, K> U;
    Eigen::Matrix<double, K, K> V;
    Eigen::Matrix<double, K, 1> s;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    if constexpr (D == 2 && K == 2) {
      const Svd2 svd = rotation ? signedSvd2(F, *rotation) : signedSvd2(F);
      U = svd.U, V = svd.V, s = svd.s;
    } else if constexpr (D == 3 && K == 3) {
      Eigen::Quaterniond local = Eigen::Quaterniond::Identity();
      Eigen::Quaterniond& q = warm ? *warm : local;
      const Mat3 R = rotation ? *rotation : polarRotation3(F, q);
      const Svd3 svd = known_svd ? *known_svd : signedSvd3(F, R, warm_eigen);
      U = svd.U, V = svd.V, s = svd.s;
    } else {
      const Svd32 svd = svd32(F);
      U = svd.U, V = svd.V, s = svd.s, normal = svd.normal;
    }
    if (known_h && !dP) {  // the projected singular values, from volumeSpectrum3Batch
      const Eigen::Map<const Eigen::Matrix<double, K, 1>> h(known_h);
      return U * h.asDiagonal() * V.transpose();
    }
    const VolumeSpectrum<K> sp = volumeSpectrum<K>(s, lo, hi, dP != nullptr);
    if (dP) *dP = spectralDerivative<D, K>(U, V, sp, normal);
    return U * sp.h.asDiagonal() * V.transpose();
  }

  // A rotation group with a volume term on the same elements (g.volume_weight): one
  // projection P = (w_s R + w_v P_v) / w of weight w = w_s + w_v, which gives the same global
  // matrix, right-hand side and Hessian as the two terms, sharing F and its polar rotation.
  static MatF strainAndVolume(const ConstraintGroup& g, int i, const MatF& F,
                              Eigen::Quaterniond* warm, Eigen::Quaterniond* warm_eigen, MatDP* dP,
                              double* energy, const MatF* known_rotation, const Svd3* known_svd,
                              const double* known_h) {
    const double w = g.weight[i], wv = g.volume_weight[i], ws = w - wv;
    MatDP dR, dV;
    const MatF R = rotation(F, warm, dP ? &dR : nullptr, known_rotation);
    const MatF Pv = volume(F, g.range_min, g.range_max, warm, warm_eigen, dP ? &dV : nullptr, &R,
                           known_svd, known_h);
    if (energy) *energy = 0.5 * ws * (F - R).squaredNorm() + 0.5 * wv * (F - Pv).squaredNorm();
    if (dP) *dP = (ws * dR + wv * dV) / w;
    return (ws * R + wv * Pv) / w;
  }

  // P(F) of constraint i, its derivative (if dP) and its energy w/2 ||F - P||^2 (if energy;
  // the sum over both terms for a fused strain and volume constraint). `known_rotation` and
  // `known_svd` (3x3 only, optional): F's polar rotation and signed SVD, if already computed
  // (by the batched kernels below); `known_h` (with known_svd, no dP): the projected singular
  // values of the volume term.
  static MatF project(const ConstraintGroup& g, int i, const MatF& F, Eigen::Quaterniond* warm,
                      Eigen::Quaterniond* warm_eigen, MatDP* dP, double* energy = nullptr,
                      const MatF* known_rotation = nullptr, const Svd3* known_svd = nullptr,
                      const double* known_h = nullptr) {
    if constexpr (K != 1) {
      if (g.kind == ProjectionKind::Rotation && !g.volume_weight.empty())
        return strainAndVolume(g, i, F, warm, warm_eigen, dP, energy, known_rotation, known_svd,
                               known_h);
      if (g.kind != ProjectionKind::Bending) {
        const MatF P = g.kind == ProjectionKind::Rotation
                           ? rotation(F, warm, dP, known_rotation)
                           : volume(F, g.range_min, g.range_max, warm, warm_eigen, dP,
                                    known_rotation, known_svd, known_h);
        if (energy) *energy = 0.5 * g.weight[i] * (F - P).squaredNorm();
        return P;
      }
    }
    MatF P = MatF::Zero();
    if (dP) dP->setZero();
    if constexpr (K == 1) {
      const double n0 = g.rest_norm[i];
      const double len = F.norm();
      if (n0 > 0.0 && len > 1e-12 * n0) {
        const Eigen::Matrix<double, D, 1> e = F / len;
        P = n0 * e;
        if (dP) *dP = (n0 / len) * (MatDP::Identity() - e * e.transpose());
      }
    }
    if (energy) *energy = 0.5 * g.weight[i] * (F - P).squaredNorm();
    return P;
  }
};

// Per-element warm starts of the iterative 3x3 decompositions (tets: polar rotation, and for
// the volume term also the eigenvectors of the stretch), sized on first use.
template <int D, int K>
bool prepareWarmStarts(ConstraintGroup& g) {
  const bool use_warm = D == 3 && K == 3 && g.kind != ProjectionKind::Bending;
  if (!use_warm) return false;
  const size_t count = static_cast<size_t>(g.count());
  if (g.warm.size() != count) g.warm.assign(count, Eigen::Quaterniond::Identity());
  if ((g.kind == ProjectionKind::Volume || !g.volume_weight.empty()) &&
      g.warm_eigen.size() != count)
    g.warm_eigen.assign(count, Eigen::Quaterniond::Identity());
  return true;
}

inline Eigen::Quaterniond* warmEigen(ConstraintGroup& g, int i, bool use_warm) {
  return use_warm && (g.kind == ProjectionKind::Volume || !g.volume_weight.empty())
             ? &g.warm_eigen[i]
             : nullptr;
}

// Calls body(i, F_i, known_rotation, known_svd, known_h) for the elements elements[0 .. count)
// (all of the group's if `elements` is null) and returns the sum of the results (in element
// order on each thread). Tets with a volume term go in batches whose stretch eigenvectors and
// projected singular values are computed side by side (tet_stretch_batch.hpp,
// batched_volume_spectrum3.hpp) unless elementSimdPath() is Off; the body then receives their
// polar rotations, signed SVDs and h, else null pointers (the kernels compute them).
template <int D, int K, int NN, class Body>
double forEachElement(ConstraintGroup& g, const Eigen::MatrixXd& X, const int* elements, int count,
                      int threads, bool parallel, Body&& body) {
  using MatF = typename Kernel<D, K>::MatF;
  auto gradient = [&](int i) {
    const int* nodes = g.nodesOf(i);
    const Eigen::Map<const Eigen::Matrix<double, NN, K>> G(g.gOf(i));
    Eigen::Matrix<double, NN, D> Xe;
    for (int a = 0; a < NN; ++a) Xe.row(a) = X.row(nodes[a]);
    return MatF(Xe.transpose() * G);
  };
  double total = 0.0;
  if constexpr (D == 3 && K == 3) {
    const SimdPath path = elementSimdPath();
    const bool fused = g.kind == ProjectionKind::Rotation && !g.volume_weight.empty();
    if (path != SimdPath::Off && (fused || g.kind == ProjectionKind::Volume)) {
      const int batches = (count + kSimdBatch - 1) / kSimdBatch;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : total) if (parallel)
      for (int bi = 0; bi < batches; ++bi) {
        TetStretchBatch batch;
        const int begin = bi * kSimdBatch;
        batch.lanes = std::min(kSimdBatch, count - begin);
        int index[kSimdBatch];
        for (int l = 0; l < batch.lanes; ++l) {
          const int i = index[l] = elements ? elements[begin + l] : begin + l;
          batch.F[l] = gradient(i);
          // As Kernel::volume: inside a band the projection needs no decomposition.
          const double p = batch.F[l].determinant();
          batch.needs_svd[l] = !(g.range_min < g.range_max && p >= g.range_min && p <= g.range_max);
          batch.needs_rotation[l] = fused || batch.needs_svd[l];
          batch.warm[l] = &g.warm[i];
          batch.warm_eigen[l] = &g.warm_eigen[i];
        }
        computeTetStretches(path, batch);
        VolumeSpectrum3Batch spectrum;
        projectStretchSpectrum(path, batch, g.range_min, g.range_max, spectrum);
        for (int l = 0; l < batch.lanes; ++l) {
          const double h[3] = {spectrum.h[0][l], spectrum.h[1][l], spectrum.h[2][l]};
          total +=
              body(index[l], batch.F[l], batch.needs_rotation[l] ? &batch.R[l] : nullptr,
                   batch.needs_svd[l] ? &batch.svd[l] : nullptr, batch.needs_svd[l] ? h : nullptr);
        }
      }
      return total;
    }
  }
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : total) if (parallel)
  for (int k = 0; k < count; ++k) {
    const int i = elements ? elements[k] : k;
    total += body(i, gradient(i), nullptr, nullptr, nullptr);
  }
  return total;
}

template <int D, int K, int NN>
double projectAll(ConstraintGroup& g, const Eigen::MatrixXd& X, Eigen::MatrixXd* Pstack,
                  int row_offset, int threads) {
  using Ker = Kernel<D, K>;
  const int count = g.count();
  const bool use_warm = prepareWarmStarts<D, K>(g);
  return forEachElement<D, K, NN>(
      g, X, nullptr, count, threads, threads > 1 && count >= kParallelMinimum,
      [&](int i, const typename Ker::MatF& F, const typename Ker::MatF* R, const Svd3* svd,
          const double* h) {
        double element_energy = 0.0;
        const typename Ker::MatF P =
            Ker::project(g, i, F, use_warm ? &g.warm[i] : nullptr, warmEigen(g, i, use_warm),
                         nullptr, &element_energy, R, svd, h);
        if (Pstack) Pstack->block(row_offset + i * K, 0, K, D) = P.transpose();
        return element_energy;
      });
}

template <int D, int K, int NN>
void hessianAll(ConstraintGroup& g, const Eigen::MatrixXd& X, const std::vector<int>& elements,
                int threads, const CorrectionSink& sink) {
  using Ker = Kernel<D, K>;
  constexpr int ND = NN * D;
  const int count = static_cast<int>(elements.size());
  const bool use_warm = prepareWarmStarts<D, K>(g);
  if constexpr (D == 3 && K == 3 && NN == 4) {
    const SimdPath path = elementSimdPath();
    if (path != SimdPath::Off && g.kind != ProjectionKind::Bending) {
      tetHessianBlocks(g, X, elements, threads, threads > 1 && count >= kParallelColourMinimum,
                       path, sink);
      return;
    }
  }
  forEachElement<D, K, NN>(g, X, elements.data(), count, threads,
                           threads > 1 && count >= kParallelColourMinimum,
                           [&](int i, const typename Ker::MatF& F, const typename Ker::MatF* R,
                               const Svd3* svd, const double*) {
                             const Eigen::Map<const Eigen::Matrix<double, NN, K>> G(g.gOf(i));
                             typename Ker::MatDP dP;
                             Ker::project(g, i, F, use_warm ? &g.warm[i] : nullptr,
                                          warmEigen(g, i, use_warm), &dP, nullptr, R, svd);
                             // T[(r,c),(b,j)] = sum_c' dP[(r,c),(j,c')] G(b,c'); Hvar[(a,r),(b,j)]
                             // = w sum_c G(a,c) T.
                             Eigen::Matrix<double, D * K, ND> T;
                             for (int b = 0; b < NN; ++b)
                               for (int j = 0; j < D; ++j)
                                 T.col(b * D + j) = dP.middleCols(j * K, K) * G.row(b).transpose();
                             Eigen::Matrix<double, ND, ND, Eigen::RowMajor> H;
                             const double w = g.weight[i];
                             for (int a = 0; a < NN; ++a)
                               for (int r = 0; r < D; ++r)
                                 H.row(a * D + r) = w * (G.row(a) * T.middleRows(r * K, K));
                             sink(i, H.data());
                             return 0.0;
                           });
}

template <class Fn>
auto dispatch(const ConstraintGroup& g, Fn&& fn) {
  if (g.dim == 2 && g.cols == 2 && g.nodes_per == 3) return fn(std::integral_constant<int, 0>{});
  if (g.dim == 3 && g.cols == 3 && g.nodes_per == 4) return fn(std::integral_constant<int, 1>{});
  if (g.dim == 3 && g.cols == 2 && g.nodes_per == 3) return fn(std::integral_constant<int, 2>{});
  return fn(std::integral_constant<int, 3>{});  // 3 x 1 bending hinge on 4 nodes
}

}  // namespace

double projectGroup(ConstraintGroup& group, const Eigen::MatrixXd& X, Eigen::MatrixXd* Pstack,
                    int row_offset, int threads) {
  return dispatch(group, [&](auto tag) {
    constexpr int t = decltype(tag)::value;
    if constexpr (t == 0) return projectAll<2, 2, 3>(group, X, Pstack, row_offset, threads);
    if constexpr (t == 1) return projectAll<3, 3, 4>(group, X, Pstack, row_offset, threads);
    if constexpr (t == 2) return projectAll<3, 2, 3>(group, X, Pstack, row_offset, threads);
    if constexpr (t == 3) return projectAll<3, 1, 4>(group, X, Pstack, row_offset, threads);
  });
}

void hessianCorrections(ConstraintGroup& group, const Eigen::MatrixXd& X,
                        const std::vector<int>& elements, int threads, const CorrectionSink& sink) {
  dispatch(group, [&](auto tag) {
    constexpr int t = decltype(tag)::value;
    if constexpr (t == 0) hessianAll<2, 2, 3>(group, X, elements, threads, sink);
    if constexpr (t == 1) hessianAll<3, 3, 4>(group, X, elements, threads, sink);
    if constexpr (t == 2) hessianAll<3, 2, 3>(group, X, elements, threads, sink);
    if constexpr (t == 3) hessianAll<3, 1, 4>(group, X, elements, threads, sink);
    return 0;
  });
}

std::vector<std::vector<int>> colourByNodes(const ConstraintGroup& group, int node_count) {
  std::vector<std::vector<int>> colours;
  // For each node, the bit set of colours already used by its constraints (up to 64 colours
  // per 64-bit word; meshes need far fewer than 64 for one group).
  std::vector<std::vector<uint64_t>> used(static_cast<size_t>(node_count));
  for (int i = 0; i < group.count(); ++i) {
    const int* nodes = group.nodesOf(i);
    int colour = 0;
    for (;; ++colour) {
      const size_t word = static_cast<size_t>(colour) / 64;
      const uint64_t bit = uint64_t{1} << (colour % 64);
      bool free = true;
      for (int a = 0; a < group.nodes_per && free; ++a) {
        const std::vector<uint64_t>& u = used[static_cast<size_t>(nodes[a])];
        free = word >= u.size() || !(u[word] & bit);
      }
      if (free) break;
    }
    const size_t word = static_cast<size_t>(colour) / 64;
    for (int a = 0; a < group.nodes_per; ++a) {
      std::vector<uint64_t>& u = used[static_cast<size_t>(nodes[a])];
      if (u.size() <= word) u.resize(word + 1, 0);
      u[word] |= uint64_t{1} << (colour % 64);
    }
    if (static_cast<int>(colours.size()) <= colour) colours.resize(colour + 1);
    colours[colour].push_back(i);
  }
  return colours;
}

namespace {
template <int D, int K>
Eigen::MatrixXd oneProjection(const ConstraintGroup& g, int i, const Eigen::MatrixXd& F,
                              Eigen::Quaterniond* warm, bool derivative) {
  typename Kernel<D, K>::MatF Ff = F;
  typename Kernel<D, K>::MatDP dP;
  const typename Kernel<D, K>::MatF P =
      Kernel<D, K>::project(g, i, Ff, warm, nullptr, derivative ? &dP : nullptr);
  if (derivative) return dP;
  return P;
}
}  // namespace

namespace {
/// One element's projection (or its derivative) for the group's (d, k) kernel.
Eigen::MatrixXd dispatchOne(const ConstraintGroup& group, int i, const Eigen::MatrixXd& F,
                            Eigen::Quaterniond* warm, bool derivative) {
  return dispatch(group, [&](auto tag) -> Eigen::MatrixXd {
    constexpr int t = decltype(tag)::value;
    if constexpr (t == 0) return oneProjection<2, 2>(group, i, F, warm, derivative);
    if constexpr (t == 1) return oneProjection<3, 3>(group, i, F, warm, derivative);
    if constexpr (t == 2) return oneProjection<3, 2>(group, i, F, warm, derivative);
    if constexpr (t == 3) return oneProjection<3, 1>(group, i, F, warm, derivative);
  });
}
}  // namespace

Eigen::MatrixXd projectionDerivative(const ConstraintGroup& group, int i, const Eigen::MatrixXd& F,
                                     Eigen::Quaterniond* warm) {
  return dispatchOne(group, i, F, warm, true);
}

Eigen::MatrixXd projectOne(const ConstraintGroup& group, int i, const Eigen::MatrixXd& F,
                           Eigen::Quaterniond* warm) {
  return dispatchOne(group, i, F, warm, false);
}

}  // namespace softafford::pd
