// Solves A X = B with a CHOLMOD Cholesky factor P A P^T = L L^T (supernodal or simplicial LL'),
// for several right-hand sides at once, without BLAS.
//
// CHOLMOD's own solve calls dtrsm and dgemm once per supernode per triangle. With the few
// right-hand sides of a sensitivity solve (d * contacts columns) and the many small
// supernodes of a tet Hessian, those calls spend much of their time in the BLAS's packing
// copies and call overhead (perf: docs/performance.md). Here the right-hand sides are
// held row-major (the W values of one row side by side, W = 4, 8 or 16: one or two SIMD
// registers), so every entry of L costs one vector multiply-add, and the blocks of a supernode
// are swept with several independent accumulators.
//
// Plain arrays only cross this interface: the file is compiled for the baseline instruction
// set and with target("avx2") / target("avx512f"), chosen at run time (simd_path.hpp). Every
// path computes X to rounding against CHOLMOD's solve (tested to 1e-12 in
// pd_triangular_solve_test), unless L is read in single precision (x_single).
#pragma once

#include <vector>

#include "simd_path.hpp"

namespace softafford::pd {

/// A view of a CHOLMOD LL' factor (its arrays, not copied; int indices).
struct CholeskyView {
  int n = 0;
  const int* perm = nullptr;  ///< row k of P A is row perm[k] of A (null: identity)
  const double* x = nullptr;  ///< the values of L
  /// If not null: the values of L rounded to single precision, read instead of x (half the
  /// memory traffic; the right-hand sides and all arithmetic stay in double).
  const float* x_single = nullptr;
  // Supernodal (supernodes > 0): CHOLMOD's super, pi, px, s.
  int supernodes = 0;
  const int* super = nullptr;
  const int* pi = nullptr;
  const int* px = nullptr;
  const int* s = nullptr;
  // Simplicial (supernodes == 0): column j has nz[j] entries from p[j], the diagonal first.
  const int* p = nullptr;
  const int* i = nullptr;
  const int* nz = nullptr;
};

/// X = A^{-1} B for `columns` right-hand sides, B and X column-major n x columns with leading
/// dimensions ldb, ldx (X may not alias B). `work` is resized as needed (per-thread scratch).
/// `path` must not be Off.
void choleskySolve(SimdPath path, const CholeskyView& L, int columns, const double* B, int ldb,
                   double* X, int ldx, std::vector<double>& work);

}  // namespace softafford::pd
