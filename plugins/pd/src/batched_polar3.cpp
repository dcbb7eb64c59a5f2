#include "batched_polar3.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

// Compiled like batched_eigen3.cpp (-O3 -fno-math-errno -fno-trapping-math): vectorised lane
// loops, the same operations in every lane as polarRotation3 (which uses Eigen's quaternion
// product and norm: they may round differently in the last bit).

namespace softafford::pd {

namespace {

constexpr int L = kSimdBatch;

// R = the rotation of the unit quaternion q (Eigen's toRotationMatrix), row-major.
inline __attribute__((always_inline)) void toRotation(const double (&q)[4][L], double (&R)[9][L],
                                                      const double (&active)[L]) {
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    const double w = q[0][l], x = q[1][l], y = q[2][l], z = q[3][l];
    const double tx = 2 * x, ty = 2 * y, tz = 2 * z;
    const double twx = tx * w, twy = ty * w, twz = tz * w;
    const double txx = tx * x, txy = ty * x, txz = tz * x;
    const double tyy = ty * y, tyz = tz * y, tzz = tz * z;
    const double r[9] = {1 - (tyy + tzz), txy - twz, txz + twy, txy + twz,      1 - (txx + tzz),
                         tyz - twx,       txz - twy, tyz + twx, 1 - (txx + tyy)};
    const bool on = active[l] != 0.0;
    for (int e = 0; e < 9; ++e) R[e][l] = on ? r[e] : R[e][l];
  }
}

inline __attribute__((always_inline)) void polarLanes(int lanes, Polar3Batch& b) {
  double q[4][L], R[9][L], scale[L], active[L], converged[L];
  for (int l = lanes; l < L; ++l) {  // unused lanes: F = I from q = 1, converged at once
    for (int e = 0; e < 9; ++e) b.F[e][l] = e % 4 == 0 ? 1.0 : 0.0;
    b.q[0][l] = 1.0;
    b.q[1][l] = b.q[2][l] = b.q[3][l] = 0.0;
  }
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    const double n = std::sqrt(b.q[0][l] * b.q[0][l] + b.q[1][l] * b.q[1][l] +
                               b.q[2][l] * b.q[2][l] + b.q[3][l] * b.q[3][l]);
    for (int k = 0; k < 4; ++k) q[k][l] = b.q[k][l] / n;
    double squares = 0.0;
    for (int e = 0; e < 9; ++e) squares += b.F[e][l] * b.F[e][l];
    scale[l] = std::sqrt(squares);
    active[l] = 1.0;
    converged[l] = 0.0;
  }
  toRotation(q, R, active);
  for (int iteration = 0; iteration < 40; ++iteration) {
    double remaining = 0.0;
    SOFTAFFORD_LANES
    for (int l = 0; l < L; ++l) {
      double X[9];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          X[i * 3 + j] = R[0 * 3 + i][l] * b.F[0 * 3 + j][l] + R[1 * 3 + i][l] * b.F[1 * 3 + j][l] +
                         R[2 * 3 + i][l] * b.F[2 * 3 + j][l];
      const double g0 = X[7] - X[5], g1 = X[2] - X[6], g2 = X[3] - X[1];
      const double s00 = X[0], s11 = X[4], s22 = X[8];
      const double s01 = 0.5 * (X[1] + X[3]), s02 = 0.5 * (X[2] + X[6]), s12 = 0.5 * (X[5] + X[7]);
      const double trace = s00 + s11 + s22;
      const double sc = scale[l];
      const bool on = active[l] != 0.0;
      // scale 0: converged; a warm start so far off that tr S <= 0: the SVD (not converged)
      const bool zero = sc == 0.0;
      const bool far = trace <= 0.0 && iteration == 0;
      // Newton step: (tr S I - S) w = g by cofactors if positive definite, else a gradient step
      const double m00 = trace - s00, m11 = trace - s11, m22 = trace - s22;
      const double m01 = -s01, m02 = -s02, m12 = -s12;
      const double c00 = m11 * m22 - m12 * m12, c01 = m02 * m12 - m01 * m22,
                   c02 = m01 * m12 - m02 * m11;
      const double minor2 = m00 * m11 - m01 * m01;
      const double det = m00 * c00 + m01 * c01 + m02 * c02;
      const double floor = 1e-12 * sc;
      const bool spd = (m00 > floor) & (minor2 > floor * floor) & (det > floor * floor * floor);
      const double c11 = m00 * m22 - m02 * m02, c12 = m01 * m02 - m00 * m12;
      const double inv = 1.0 / (spd ? det : 1.0);
      const double fallback = std::abs(trace) + 1e-12 * sc;
      double w0 = spd ? (c00 * g0 + c01 * g1 + c02 * g2) * inv : g0 / fallback;
      double w1 = spd ? (c01 * g0 + c11 * g1 + c12 * g2) * inv : g1 / fallback;
      double w2 = spd ? (c02 * g0 + c12 * g1 + minor2 * g2) * inv : g2 / fallback;
      double angle = std::sqrt(w0 * w0 + w1 * w1 + w2 * w2);
      const bool tiny = angle < 1e-15;
      const double shrink = angle > 1.0 ? 1.0 / angle : 1.0;
      w0 *= shrink;
      w1 *= shrink;
      w2 *= shrink;
      angle = angle > 1.0 ? 1.0 : angle;
      const bool proceed = !(zero | far | tiny);
      const bool step = on & proceed;
      // q <- q * (1, w/2), normalised (Eigen's quaternion product)
      const double bw = 1.0, bx = 0.5 * w0, by = 0.5 * w1, bz = 0.5 * w2;
      const double aw = q[0][l], ax = q[1][l], ay = q[2][l], az = q[3][l];
      const double nw = aw * bw - ax * bx - ay * by - az * bz;
      const double nx = aw * bx + ax * bw + ay * bz - az * by;
      const double ny = aw * by + ay * bw + az * bx - ax * bz;
      const double nz = aw * bz + az * bw + ax * by - ay * bx;
      const double norm = std::sqrt(nw * nw + nx * nx + ny * ny + nz * nz);
      q[0][l] = step ? nw / norm : aw;
      q[1][l] = step ? nx / norm : ax;
      q[2][l] = step ? ny / norm : ay;
      q[3][l] = step ? nz / norm : az;
      const bool close = step & (angle < 1e-9);  // the next correction is below round-off
      const bool done_now = on & (zero | far | tiny | close);
      // as polarRotation3's checks in order: zero scale, a far warm start, a tiny correction
      const bool success = zero | (far ? false : (tiny | close));
      converged[l] = on & success ? 1.0 : converged[l];
      // R follows q for the lanes that stepped (below); `active` is cleared after that.
      active[l] = step ? 1.0 : 0.0;
      scale[l] = done_now ? -scale[l] - 1.0 : scale[l];  // mark: stop after this iteration
    }
    toRotation(q, R, active);
    SOFTAFFORD_LANES
    for (int l = 0; l < L; ++l) {
      const bool stopped = scale[l] < 0.0 || active[l] == 0.0;
      active[l] = stopped ? 0.0 : 1.0;
      remaining += active[l];
    }
    if (remaining == 0.0) break;
  }
  for (int l = 0; l < L; ++l) {
    b.converged[l] = converged[l] != 0.0;
    for (int k = 0; k < 4; ++k) b.q[k][l] = q[k][l];
    for (int e = 0; e < 9; ++e) b.R[e][l] = R[e][l];
  }
}

}  // namespace

SOFTAFFORD_PD_BATCH_KERNEL(polarRotation3Batch, Polar3Batch, polarLanes)

}  // namespace softafford::pd
