#include "tet_hessian_batch.hpp"

// Compiled like batched_eigen3.cpp (-O3 -fno-math-errno -fno-trapping-math): vectorised lane
// loops; the operations differ from the element-by-element kernels' (contractions instead of
// 9x9 and 12x12 products), so results agree to round-off, not bit for bit.

namespace softafford::pd {

namespace {

constexpr int L = kSimdBatch;
constexpr int kDofs = 12;   // (node a, coordinate r) at a*3 + r
constexpr int kTerms = 12;  // rotation 3, volume diagonal 3, pair sums 3, pair differences 3
constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};

// Hvar[p][q] = Z[p] . W[q]: Z holds each dof's factors, W the same multiplied by the weights
// and the (symmetric) operators M^-1, Jh and the pair coefficients.
struct Factors {
  double Z[kDofs][kTerms][L];
  double W[kDofs][kTerms][L];
};

inline __attribute__((always_inline)) void rotationFactors(const TetHessianBatch& b, Factors& f) {
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    // M = tr(S) I - S, S = sym(R^T F); its inverse by cofactors, zero if not finite (as
    // Kernel<3,3>::rotation).
    double X[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        X[i * 3 + j] = b.R[0 * 3 + i][l] * b.F[0 * 3 + j][l] +
                       b.R[1 * 3 + i][l] * b.F[1 * 3 + j][l] +
                       b.R[2 * 3 + i][l] * b.F[2 * 3 + j][l];
    const double s00 = X[0], s11 = X[4], s22 = X[8];
    const double s01 = 0.5 * (X[1] + X[3]), s02 = 0.5 * (X[2] + X[6]), s12 = 0.5 * (X[5] + X[7]);
    const double trace = s00 + s11 + s22;
    const double m00 = trace - s00, m11 = trace - s11, m22 = trace - s22;
    const double m01 = -s01, m02 = -s02, m12 = -s12;
    const double c00 = m11 * m22 - m12 * m12, c01 = m02 * m12 - m01 * m22,
                 c02 = m01 * m12 - m02 * m11;
    const double c11 = m00 * m22 - m02 * m02, c12 = m01 * m02 - m00 * m12,
                 c22 = m00 * m11 - m01 * m01;
    const double det = m00 * c00 + m01 * c01 + m02 * c02;
    const double inv = 1.0 / det;
    double Mi[9] = {c00 * inv, c01 * inv, c02 * inv, c01 * inv, c11 * inv,
                    c12 * inv, c02 * inv, c12 * inv, c22 * inv};
    double probe = 0.0;  // NaN if an entry is not finite
    for (int e = 0; e < 9; ++e) probe += Mi[e] - Mi[e];
    const double ws = probe == 0.0 ? b.w_rotation[l] : 0.0;
    for (int e = 0; e < 9; ++e) Mi[e] = probe == 0.0 ? ws * Mi[e] : 0.0;
    for (int a = 0; a < 4; ++a) {
      const double g0 = b.G[a * 3 + 0][l], g1 = b.G[a * 3 + 1][l], g2 = b.G[a * 3 + 2][l];
      for (int r = 0; r < 3; ++r) {
        const double R0 = b.R[r * 3 + 0][l], R1 = b.R[r * 3 + 1][l], R2 = b.R[r * 3 + 2][l];
        const double beta[3] = {g1 * R2 - g2 * R1, g2 * R0 - g0 * R2, g0 * R1 - g1 * R0};
        const int p = a * 3 + r;
        for (int k = 0; k < 3; ++k) {
          f.Z[p][k][l] = beta[k];
          f.W[p][k][l] =
              Mi[k * 3 + 0] * beta[0] + Mi[k * 3 + 1] * beta[1] + Mi[k * 3 + 2] * beta[2];
        }
      }
    }
  }
}

inline __attribute__((always_inline)) void volumeFactors(const TetHessianBatch& b, Factors& f) {
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    const double wv = b.w_volume[l];
    double sym[3], anti[3];
    for (int k = 0; k < 3; ++k) {
      sym[k] = 0.5 * wv * b.csym[k][l];
      anti[k] = 0.5 * wv * b.canti[k][l];
    }
    for (int a = 0; a < 4; ++a) {
      double gh[3];  // V^T g_a
      for (int k = 0; k < 3; ++k)
        gh[k] = b.V[0 * 3 + k][l] * b.G[a * 3 + 0][l] + b.V[1 * 3 + k][l] * b.G[a * 3 + 1][l] +
                b.V[2 * 3 + k][l] * b.G[a * 3 + 2][l];
      for (int r = 0; r < 3; ++r) {
        const int p = a * 3 + r;
        const double u[3] = {b.U[r * 3 + 0][l], b.U[r * 3 + 1][l], b.U[r * 3 + 2][l]};
        double d[3];
        for (int i = 0; i < 3; ++i) d[i] = u[i] * gh[i];
        for (int i = 0; i < 3; ++i) {
          f.Z[p][3 + i][l] = d[i];
          f.W[p][3 + i][l] = wv * (b.Jh[i * 3 + 0][l] * d[0] + b.Jh[i * 3 + 1][l] * d[1] +
                                   b.Jh[i * 3 + 2][l] * d[2]);
        }
        for (int k = 0; k < 3; ++k) {
          const int i = kPairs[k][0], j = kPairs[k][1];
          const double pij = u[i] * gh[j], pji = u[j] * gh[i];
          f.Z[p][6 + k][l] = pij + pji;
          f.W[p][6 + k][l] = sym[k] * (pij + pji);
          f.Z[p][9 + k][l] = pij - pji;
          f.W[p][9 + k][l] = anti[k] * (pij - pji);
        }
      }
    }
  }
}

inline __attribute__((always_inline)) void hessianLanes(int lanes, TetHessianBatch& b) {
  for (int l = lanes; l < L; ++l) {  // unused lanes: finite inputs
    for (int e = 0; e < 12; ++e) b.G[e][l] = 0.0;
    for (int e = 0; e < 9; ++e) {
      const double one = e % 4 == 0 ? 1.0 : 0.0;
      b.F[e][l] = b.R[e][l] = b.U[e][l] = b.V[e][l] = b.Jh[e][l] = one;
    }
    b.w_rotation[l] = b.w_volume[l] = 0.0;
    for (int k = 0; k < 3; ++k) b.csym[k][l] = b.canti[k][l] = 1.0;
  }
  Factors f;
  rotationFactors(b, f);
  volumeFactors(b, f);
  int index = 0;
  for (int p = 0; p < kDofs; ++p)
    for (int q = p; q < kDofs; ++q, ++index) {
      SOFTAFFORD_LANES
      for (int l = 0; l < L; ++l) {
        double sum = 0.0;
        for (int k = 0; k < kTerms; ++k) sum += f.Z[p][k][l] * f.W[q][k][l];
        b.H[index][l] = sum;
      }
    }
}

}  // namespace

SOFTAFFORD_PD_BATCH_KERNEL(tetHessianBatch, TetHessianBatch, hessianLanes)

}  // namespace softafford::pd
