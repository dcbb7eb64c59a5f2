#include "batched_eigen3.hpp"

#include <cmath>
#include <stdexcept>

// This file is compiled with -O3 -fno-math-errno -fno-trapping-math (plugins/pd/CMakeLists.txt):
// the lane loops below are then vectorised, square roots and the selects of inactive lanes
// included (neither flag changes a computed value). The results do not depend on the
// instruction set: no contraction into FMA (ISO C++ mode), the same operations in the same
// order in every lane as symmetricEigen3.

namespace softafford::pd {

namespace {

constexpr int L = kSimdBatch;

// One Jacobi rotation in the (p, q) plane of every lane that is not done and has D(p, q) != 0
// (the others get cs = 1, sn = 0, which leaves D and V bit for bit unchanged).
template <int p, int q>
inline __attribute__((always_inline)) void rotate(double (&D)[9][L], double (&V)[9][L],
                                                  const double (&done)[L]) {
  double cs[L], sn[L];
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    const double apq = D[p * 3 + q][l];
    const bool active = (done[l] == 0.0) & (apq != 0.0);  // no branch: a vector select
    const double tau = (D[q * 3 + q][l] - D[p * 3 + p][l]) / (active ? 2.0 * apq : 1.0);
    const double t = (tau >= 0.0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1.0 + tau * tau));
    const double c = 1.0 / std::sqrt(1.0 + t * t);
    cs[l] = active ? c : 1.0;
    sn[l] = active ? t * c : 0.0;
  }
  for (int k = 0; k < 3; ++k)  // D <- D J (columns p, q)
    SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    const double dkp = D[k * 3 + p][l], dkq = D[k * 3 + q][l];
    D[k * 3 + p][l] = cs[l] * dkp - sn[l] * dkq;
    D[k * 3 + q][l] = sn[l] * dkp + cs[l] * dkq;
  }
  for (int k = 0; k < 3; ++k)  // D <- J^T D (rows p, q)
    SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    const double dpk = D[p * 3 + k][l], dqk = D[q * 3 + k][l];
    D[p * 3 + k][l] = cs[l] * dpk - sn[l] * dqk;
    D[q * 3 + k][l] = sn[l] * dpk + cs[l] * dqk;
  }
  for (int k = 0; k < 3; ++k)  // V <- V J
    SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    const double vkp = V[k * 3 + p][l], vkq = V[k * 3 + q][l];
    V[k * 3 + p][l] = cs[l] * vkp - sn[l] * vkq;
    V[k * 3 + q][l] = sn[l] * vkp + cs[l] * vkq;
  }
}

// The body of every path; inlined into each target-specific wrapper below, so that it is
// vectorised for that wrapper's instruction set.
inline __attribute__((always_inline)) void jacobiLanes(int lanes, Eigen3Batch& b) {
  double D[9][L], V[9][L], T[9][L], tolerance[L], done[L];
  for (int l = lanes; l < L; ++l)  // unused lanes: a zero matrix, done at once
    for (int e = 0; e < 9; ++e) {
      b.S[e][l] = 0.0;
      b.V[e][l] = e % 4 == 0 ? 1.0 : 0.0;
    }
  for (int e = 0; e < 9; ++e) SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) V[e][l] = b.V[e][l];
  // D = V^T S V
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l)
    T[i * 3 + j][l] = V[0 * 3 + i][l] * b.S[0 * 3 + j][l] + V[1 * 3 + i][l] * b.S[1 * 3 + j][l] +
                      V[2 * 3 + i][l] * b.S[2 * 3 + j][l];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l)
    D[i * 3 + j][l] = T[i * 3 + 0][l] * V[0 * 3 + j][l] + T[i * 3 + 1][l] * V[1 * 3 + j][l] +
                      T[i * 3 + 2][l] * V[2 * 3 + j][l];
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    double squares = 0.0;
    for (int e = 0; e < 9; ++e) squares += b.S[e][l] * b.S[e][l];
    const double scale = std::sqrt(squares);
    tolerance[l] = (1e-15 * scale) * (1e-15 * scale);
    done[l] = scale == 0.0 ? 1.0 : 0.0;
  }
  for (int sweep = 0; sweep < 12; ++sweep) {
    double remaining = 0.0;
    SOFTAFFORD_LANES
    for (int l = 0; l < L; ++l) {
      const double off = D[1][l] * D[1][l] + D[2][l] * D[2][l] + D[5][l] * D[5][l];
      if (off <= tolerance[l]) done[l] = 1.0;
      remaining += 1.0 - done[l];
    }
    if (remaining == 0.0) break;
    rotate<0, 1>(D, V, done);
    rotate<0, 2>(D, V, done);
    rotate<1, 2>(D, V, done);
  }
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    // A lane that was still rotating in the last sweep has not been checked since.
    b.converged[l] = done[l] != 0.0;
    for (int k = 0; k < 3; ++k) b.lambda[k][l] = D[k * 4][l];
  }
  for (int e = 0; e < 9; ++e) SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) b.V[e][l] = V[e][l];
}

}  // namespace

SOFTAFFORD_PD_BATCH_KERNEL(symmetricEigen3Batch, Eigen3Batch, jacobiLanes)

}  // namespace softafford::pd
