// The Hessian corrections Hvar = K^T (w_s dR/dF + w_v dP_v/dF) K of up to kSimdBatch tets at
// once, one tet per SIMD lane (structure of arrays), from quantities the caller has already
// computed: F, its polar rotation R and, for a volume term outside its band, the signed SVD
// and the spectral coefficients of the volume projection. Same interface rules and run-time
// choice of instruction set as batched_eigen3.hpp; the numbers are those of the
// element-by-element kernels (constraint_group.cpp) up to round-off (tested to 1e-12).
//
// Both terms are contracted with K = G^T (x) I3 (F = X_e^T G) without forming dP/dF:
//   rotation: dR/dF = B^T M^-1 B (B's column (r,c) = e_c x R_r, M = tr(S) I - S, S = sym R^T F),
//     so Hvar_R[(a,r),(b,j)] = w_s beta_ar . M^-1 beta_bj with beta_ar = g_a x R_r (g_a = row a
//     of G);
//   volume: dP_v/dF = (U (x) V) L (U (x) V)^T, L acting on U^T dF V: Jh on the diagonal and, on
//     each pair (i,k), 1/2 csym on (dF_ik + dF_ki) and 1/2 canti on (dF_ik - dF_ki); the node
//     displacement (a,r) gives U^T dF V = U_r^T (V^T g_a)^T, so each entry is a short dot
//     product of two 9-vectors. Inside its band the volume term is the identity, which is
//     U = V = Jh = I, csym = canti = 1.
#pragma once

#include "simd_path.hpp"

namespace softafford::pd {

/// Entry e of lane l at [e][l]; 3x3 matrices row-major. Lanes >= `lanes` are ignored.
struct TetHessianBatch {
  double G[12][kSimdBatch];       ///< in: G(a, c) at a*3 + c
  double F[9][kSimdBatch];        ///< in: deformation gradient
  double R[9][kSimdBatch];        ///< in: its polar rotation (any rotation if w_rotation = 0)
  double w_rotation[kSimdBatch];  ///< in: weight of the rotation term
  double w_volume[kSimdBatch];    ///< in: weight of the volume term
  double U[9][kSimdBatch];        ///< in: volume term: signed SVD F = U diag(s) V^T ...
  double V[9][kSimdBatch];
  double Jh[9][kSimdBatch];     ///< ... dh/ds of the projected singular values h(s) ...
  double csym[3][kSimdBatch];   ///< ... and the pair coefficients, pairs (0,1), (0,2), (1,2)
  double canti[3][kSimdBatch];  ///<     (identity values inside the band: see above)
  double H[78][kSimdBatch];     ///< out: upper triangle of the 12x12 Hvar, row by row
};

/// Fills H of lanes 0..lanes-1 on `path` (not SimdPath::Off).
void tetHessianBatch(SimdPath path, int lanes, TetHessianBatch& batch);

/// Index into TetHessianBatch::H of entry (p, q) of the symmetric 12x12 block.
constexpr int tetHessianUpperIndex(int p, int q) {
  if (p > q) {
    const int t = p;
    p = q;
    q = t;
  }
  return p * 12 - p * (p - 1) / 2 + (q - p);
}

}  // namespace softafford::pd
