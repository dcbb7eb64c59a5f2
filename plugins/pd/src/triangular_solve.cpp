#include "triangular_solve.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

// Compiled with -O3 (plugins/pd/CMakeLists.txt): the loops over the W values of a row
// (`for c < W`) become one or two vector instructions.

// The vector helpers below are always inlined into functions of one instruction set, so no
// vector crosses a call boundary whose ABI GCC warns about.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace softafford::pd {

namespace {

using std::size_t;

// One row of W right-hand-side values as W / N native vectors of N doubles (N = 8 on the
// AVX-512 path, 4 on AVX2, 2 on the SSE2 baseline), with the few operations the sweeps need.
template <int W, int N>
struct Row {
  typedef double Native __attribute__((vector_size(N * sizeof(double))));
  // The same vector at any double's address (unaligned, may alias doubles).
  typedef double Unaligned
      __attribute__((vector_size(N * sizeof(double)), aligned(sizeof(double)), may_alias));
  static constexpr int kParts = W / N;
  Native part[kParts];
};

template <int W, int N>
inline __attribute__((always_inline)) Row<W, N> load(const double* p) {
  using U = typename Row<W, N>::Unaligned;
  Row<W, N> r;
  for (int k = 0; k < Row<W, N>::kParts; ++k) r.part[k] = *reinterpret_cast<const U*>(p + k * N);
  return r;
}
template <int W, int N>
inline __attribute__((always_inline)) void store(double* p, const Row<W, N>& r) {
  using U = typename Row<W, N>::Unaligned;
  for (int k = 0; k < Row<W, N>::kParts; ++k) *reinterpret_cast<U*>(p + k * N) = r.part[k];
}
template <int W, int N>
inline __attribute__((always_inline)) Row<W, N> zero() {
  Row<W, N> r;
  for (int k = 0; k < Row<W, N>::kParts; ++k) r.part[k] = typename Row<W, N>::Native{};
  return r;
}
/// a += l * y
template <int W, int N>
inline __attribute__((always_inline)) void madd(Row<W, N>& a, double l, const Row<W, N>& y) {
  for (int k = 0; k < Row<W, N>::kParts; ++k) a.part[k] += l * y.part[k];
}
/// a -= l * y
template <int W, int N>
inline __attribute__((always_inline)) void msub(Row<W, N>& a, double l, const Row<W, N>& y) {
  for (int k = 0; k < Row<W, N>::kParts; ++k) a.part[k] -= l * y.part[k];
}
/// a -= b
template <int W, int N>
inline __attribute__((always_inline)) void sub(Row<W, N>& a, const Row<W, N>& b) {
  for (int k = 0; k < Row<W, N>::kParts; ++k) a.part[k] -= b.part[k];
}
/// a /= d
template <int W, int N>
inline __attribute__((always_inline)) void divide(Row<W, N>& a, double d) {
  for (int k = 0; k < Row<W, N>::kParts; ++k) a.part[k] /= d;
}
/// y(p) -= a
template <int W, int N>
inline __attribute__((always_inline)) void subtractFrom(double* p, const Row<W, N>& a) {
  Row<W, N> y = load<W, N>(p);
  sub(y, a);
  store(p, y);
}

template <class T>
inline const T* valuesOf(const CholeskyView& L);
template <>
inline const double* valuesOf<double>(const CholeskyView& L) {
  return L.x;
}
template <>
inline const float* valuesOf<float>(const CholeskyView& L) {
  return L.x_single;
}

// L y = y, supernode by supernode: the diagonal block by substitution, then the rows below it
// updated four at a time (four independent accumulators).
template <int W, int N, class T>
inline __attribute__((always_inline)) void superForward(const CholeskyView& L, double* Y) {
  using R = Row<W, N>;
  for (int k = 0; k < L.supernodes; ++k) {
    const int k1 = L.super[k], nscol = L.super[k + 1] - k1;
    const int* rows = L.s + L.pi[k];
    const int nsrow = L.pi[k + 1] - L.pi[k];
    const T* Lx = valuesOf<T>(L) + L.px[k];
    double* Yk = Y + static_cast<size_t>(k1) * W;
    for (int j = 0; j < nscol; ++j) {
      const T* col = Lx + static_cast<size_t>(j) * nsrow;
      R yj = load<W, N>(Yk + j * W);
      divide(yj, col[j]);
      store(Yk + j * W, yj);
      for (int i = j + 1; i < nscol; ++i) {
        R yi = load<W, N>(Yk + i * W);
        msub(yi, col[i], yj);
        store(Yk + i * W, yi);
      }
    }
    int i = nscol;
    for (; i + 4 <= nsrow; i += 4) {
      R a0 = zero<W, N>(), a1 = zero<W, N>(), a2 = zero<W, N>(), a3 = zero<W, N>();
      const T* col = Lx + i;
      for (int j = 0; j < nscol; ++j, col += nsrow) {
        const R yj = load<W, N>(Yk + j * W);
        madd(a0, col[0], yj);
        madd(a1, col[1], yj);
        madd(a2, col[2], yj);
        madd(a3, col[3], yj);
      }
      subtractFrom(Y + static_cast<size_t>(rows[i]) * W, a0);
      subtractFrom(Y + static_cast<size_t>(rows[i + 1]) * W, a1);
      subtractFrom(Y + static_cast<size_t>(rows[i + 2]) * W, a2);
      subtractFrom(Y + static_cast<size_t>(rows[i + 3]) * W, a3);
    }
    for (; i < nsrow; ++i) {
      R a = zero<W, N>();
      for (int j = 0; j < nscol; ++j)
        madd(a, Lx[static_cast<size_t>(j) * nsrow + i], load<W, N>(Yk + j * W));
      subtractFrom(Y + static_cast<size_t>(rows[i]) * W, a);
    }
  }
}

// L^T x = y, supernodes in reverse: the rows below the diagonal block first (four columns at
// a time), then the diagonal block by back substitution.
template <int W, int N, class T>
inline __attribute__((always_inline)) void superBackward(const CholeskyView& L, double* Y) {
  using R = Row<W, N>;
  for (int k = L.supernodes - 1; k >= 0; --k) {
    const int k1 = L.super[k], nscol = L.super[k + 1] - k1;
    const int* rows = L.s + L.pi[k];
    const int nsrow = L.pi[k + 1] - L.pi[k];
    const T* Lx = valuesOf<T>(L) + L.px[k];
    double* Yk = Y + static_cast<size_t>(k1) * W;
    int j = 0;
    for (; j + 4 <= nscol; j += 4) {
      R a0 = zero<W, N>(), a1 = zero<W, N>(), a2 = zero<W, N>(), a3 = zero<W, N>();
      const T* c0 = Lx + static_cast<size_t>(j) * nsrow;
      const T* c1 = c0 + nsrow;
      const T* c2 = c1 + nsrow;
      const T* c3 = c2 + nsrow;
      for (int i = nscol; i < nsrow; ++i) {
        const R y = load<W, N>(Y + static_cast<size_t>(rows[i]) * W);
        madd(a0, c0[i], y);
        madd(a1, c1[i], y);
        madd(a2, c2[i], y);
        madd(a3, c3[i], y);
      }
      double* y0 = Yk + j * W;
      subtractFrom(y0, a0);
      subtractFrom(y0 + W, a1);
      subtractFrom(y0 + 2 * W, a2);
      subtractFrom(y0 + 3 * W, a3);
    }
    for (; j < nscol; ++j) {
      R a = zero<W, N>();
      const T* col = Lx + static_cast<size_t>(j) * nsrow;
      for (int i = nscol; i < nsrow; ++i)
        madd(a, col[i], load<W, N>(Y + static_cast<size_t>(rows[i]) * W));
      subtractFrom(Yk + j * W, a);
    }
    for (int jj = nscol - 1; jj >= 0; --jj) {
      const T* col = Lx + static_cast<size_t>(jj) * nsrow;
      R yj = load<W, N>(Yk + jj * W);
      for (int i = jj + 1; i < nscol; ++i) msub(yj, col[i], load<W, N>(Yk + i * W));
      divide(yj, col[jj]);
      store(Yk + jj * W, yj);
    }
  }
}

// The same for a simplicial factor: one column at a time (the backward sums in two halves).
template <int W, int N, class T>
inline __attribute__((always_inline)) void simplicialForward(const CholeskyView& L, double* Y) {
  using R = Row<W, N>;
  for (int j = 0; j < L.n; ++j) {
    const T* col = valuesOf<T>(L) + L.p[j];
    const int* rows = L.i + L.p[j];
    const int count = L.nz[j];
    R yj = load<W, N>(Y + static_cast<size_t>(j) * W);
    divide(yj, col[0]);
    store(Y + static_cast<size_t>(j) * W, yj);
    for (int t = 1; t < count; ++t) {
      double* y = Y + static_cast<size_t>(rows[t]) * W;
      R yt = load<W, N>(y);
      msub(yt, col[t], yj);
      store(y, yt);
    }
  }
}

template <int W, int N, class T>
inline __attribute__((always_inline)) void simplicialBackward(const CholeskyView& L, double* Y) {
  using R = Row<W, N>;
  for (int j = L.n - 1; j >= 0; --j) {
    const T* col = valuesOf<T>(L) + L.p[j];
    const int* rows = L.i + L.p[j];
    const int count = L.nz[j];
    R a0 = zero<W, N>(), a1 = zero<W, N>();
    int t = 1;
    for (; t + 2 <= count; t += 2) {
      madd(a0, col[t], load<W, N>(Y + static_cast<size_t>(rows[t]) * W));
      madd(a1, col[t + 1], load<W, N>(Y + static_cast<size_t>(rows[t + 1]) * W));
    }
    if (t < count) madd(a0, col[t], load<W, N>(Y + static_cast<size_t>(rows[t]) * W));
    double* yj = Y + static_cast<size_t>(j) * W;
    R y = load<W, N>(yj);
    sub(y, a0);
    sub(y, a1);
    divide(y, col[0]);
    store(yj, y);
  }
}

// Columns [0, count) of B (count <= W) through P, L^{-1}, L^{-T}, P^T into X; Y is n x W.
template <int W, int N, class T>
inline __attribute__((always_inline)) void solveChunk(const CholeskyView& L, int count,
                                                      const double* B, int ldb, double* X, int ldx,
                                                      double* Y) {
  const int n = L.n;
  for (int k = 0; k < n; ++k) {
    const int r = L.perm ? L.perm[k] : k;
    double* y = Y + static_cast<size_t>(k) * W;
    for (int c = 0; c < count; ++c) y[c] = B[r + static_cast<size_t>(c) * ldb];
    for (int c = count; c < W; ++c) y[c] = 0.0;
  }
  if (L.supernodes > 0) {
    superForward<W, N, T>(L, Y);
    superBackward<W, N, T>(L, Y);
  } else {
    simplicialForward<W, N, T>(L, Y);
    simplicialBackward<W, N, T>(L, Y);
  }
  for (int k = 0; k < n; ++k) {
    const int r = L.perm ? L.perm[k] : k;
    const double* y = Y + static_cast<size_t>(k) * W;
    for (int c = 0; c < count; ++c) X[r + static_cast<size_t>(c) * ldx] = y[c];
  }
}

// AVX-512 vectors of up to 8 doubles (a row of 4 is one AVX2-width vector).
template <int W>
constexpr int kAvx512Native = W < 8 ? W : 8;

using ChunkFn = void (*)(const CholeskyView&, int, const double*, int, double*, int, double*);

template <int W, class T>
void chunkGeneric(const CholeskyView& L, int count, const double* B, int ldb, double* X, int ldx,
                  double* Y) {
  solveChunk<W, 2, T>(L, count, B, ldb, X, ldx, Y);
}

#if SOFTAFFORD_PD_X86_DISPATCH
template <int W, class T>
__attribute__((target("avx2,fma"))) void chunkAvx2(const CholeskyView& L, int count,
                                                   const double* B, int ldb, double* X, int ldx,
                                                   double* Y) {
  solveChunk<W, 4, T>(L, count, B, ldb, X, ldx, Y);
}
template <int W, class T>
__attribute__((target("avx512f,fma"))) void chunkAvx512(const CholeskyView& L, int count,
                                                        const double* B, int ldb, double* X,
                                                        int ldx, double* Y) {
  solveChunk<W, kAvx512Native<W>, T>(L, count, B, ldb, X, ldx, Y);
}
#endif

template <int W, class T>
ChunkFn chunkFor(SimdPath path) {
  switch (path) {
#if SOFTAFFORD_PD_X86_DISPATCH
    case SimdPath::Avx512:
      return chunkAvx512<W, T>;
    case SimdPath::Avx2:
      // Every AVX2 CPU has FMA; should one not, the baseline build is used.
      return __builtin_cpu_supports("fma") ? chunkAvx2<W, T> : chunkGeneric<W, T>;
#endif
    case SimdPath::Generic:
      return chunkGeneric<W, T>;
    default:
      throw std::invalid_argument(std::string("choleskySolve: path ") + simdPathName(path) +
                                  " cannot run it");
  }
}

}  // namespace

void choleskySolve(SimdPath path, const CholeskyView& L, int columns, const double* B, int ldb,
                   double* X, int ldx, std::vector<double>& work) {
  if (columns <= 0 || L.n == 0) return;
  const int widest = columns <= 4 ? 4 : columns <= 8 ? 8 : 16;
  const size_t needed = static_cast<size_t>(L.n) * static_cast<size_t>(widest);
  if (work.size() < needed) work.resize(needed);
  for (int first = 0; first < columns;) {
    const int remaining = columns - first;
    const int width = remaining <= 4 ? 4 : remaining <= 8 ? 8 : 16;
    const int count = std::min(remaining, width);
    const ChunkFn fn = L.x_single ? (width == 4   ? chunkFor<4, float>(path)
                                     : width == 8 ? chunkFor<8, float>(path)
                                                  : chunkFor<16, float>(path))
                                  : (width == 4   ? chunkFor<4, double>(path)
                                     : width == 8 ? chunkFor<8, double>(path)
                                                  : chunkFor<16, double>(path));
    fn(L, count, B + static_cast<size_t>(first) * ldb, ldb, X + static_cast<size_t>(first) * ldx,
       ldx, work.data());
    first += count;
  }
}

}  // namespace softafford::pd
