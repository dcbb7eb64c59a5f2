#include "batched_volume_spectrum3.hpp"

#include <algorithm>
#include <cmath>

// Compiled like batched_eigen3.cpp (-O3 -fno-math-errno -fno-trapping-math): vectorised lane
// loops with the operations of volumeSpectrum<3> and solveKappa<3> in each lane; log1p (for
// |x| >= 1e-3, mostly the first Newton step) is called lane by lane outside the vector loop.

namespace softafford::pd {

namespace {

constexpr int L = kSimdBatch;
constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};

inline __attribute__((always_inline)) bool finite(double x) {
  return x - x == 0.0;
}

inline __attribute__((always_inline)) void spectrumLanes(int lanes, VolumeSpectrum3Batch& b) {
  double s[3][L], c[L], lower[L], kappa[L], x[L], df[L], f[L], active[L], exact[L];
  for (int l = lanes; l < L; ++l)  // unused lanes: the rest state, on the manifold at once
    b.s[0][l] = b.s[1][l] = b.s[2][l] = 1.0;
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    const double p = b.s[0][l] * b.s[1][l] * b.s[2][l];
    c[l] = std::min(std::max(p, b.lo), b.hi);
    for (int k = 0; k < 3; ++k) s[k][l] = std::max(std::abs(b.s[k][l]), 1e-9);
    const double m = std::min(std::min(s[0][l] * s[0][l], s[1][l] * s[1][l]), s[2][l] * s[2][l]);
    lower[l] = -0.25 * m;
    const double inverse_squares =
        1.0 / (s[0][l] * s[0][l]) + 1.0 / (s[1][l] * s[1][l]) + 1.0 / (s[2][l] * s[2][l]);
    const double k0 = (c[l] / (s[0][l] * s[1][l] * s[2][l]) - 1.0) / inverse_squares;
    kappa[l] = k0 <= lower[l] ? 0.5 * lower[l] : k0;
    // As volumeSpectrum<3> (plusRootsAreExact): below half the product the plus roots may not
    // be the closest point; those (rare) lanes get exactVolumeSpectrumLane after the loops.
    const bool plus = c[l] >= 0.5 * (s[0][l] * s[1][l] * s[2][l]);
    exact[l] = l < lanes && !plus ? 1.0 : 0.0;
    active[l] = l < lanes && plus ? 1.0 : 0.0;
  }
  for (int it = 0; it < 60; ++it) {
    SOFTAFFORD_LANES
    for (int l = 0; l < L; ++l) {
      double product = 1.0, d = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double r = std::sqrt(std::max(s[k][l] * s[k][l] + 4.0 * kappa[l], 0.0));
        const double phi = 0.5 * (s[k][l] + r);
        product *= phi;
        d += 1.0 / (r * phi);
      }
      df[l] = d;
      const double xl = x[l] = product / c[l] - 1.0;
      // log(1 + x) near 0 (log1pNear0 in constraint_group.cpp)
      f[l] = xl * (1.0 - xl * (0.5 - xl * (1.0 / 3.0 - xl * (0.25 - 0.2 * xl))));
    }
    for (int l = 0; l < L; ++l)
      if (active[l] != 0.0 && std::abs(x[l]) >= 1e-3) f[l] = std::log1p(x[l]);
    SOFTAFFORD_LANES
    for (int l = 0; l < L; ++l) {
      const double fl = f[l], d = df[l], k = kappa[l];
      const bool on = active[l] != 0.0;
      const bool bad = !finite(fl) || !finite(d) || d <= 0.0 || std::abs(fl) <= 1e-15;
      double next = k - fl / d;
      next = next <= lower[l] ? 0.5 * (k + lower[l]) : next;
      const double change = std::abs(next - k);
      const bool step = on && !bad;
      kappa[l] = step ? next : k;
      const bool stop = !step || change <= 1e-15 * std::abs(next) || std::abs(fl) <= 1e-8;
      active[l] = on && !stop ? 1.0 : 0.0;
    }
    if (std::none_of(active, active + L, [](double a) { return a != 0.0; })) break;
  }
  SOFTAFFORD_LANES
  for (int l = 0; l < L; ++l) {
    double r[3], h[3], ds[3], dk[3], denom = 0.0;
    for (int k = 0; k < 3; ++k) {
      r[k] = std::sqrt(std::max(s[k][l] * s[k][l] + 4.0 * kappa[l], 1e-300));
      h[k] = 0.5 * (s[k][l] + r[k]);
      ds[k] = 0.5 * (1.0 + s[k][l] / r[k]);
      dk[k] = 1.0 / r[k];
      denom += dk[k] / h[k];
      b.s[k][l] = s[k][l];
      b.r[k][l] = r[k];
      b.h[k][l] = h[k];
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double dkappa_dsj = -(ds[j] / h[j]) / denom;
        b.Jh[i * 3 + j][l] = (i == j ? ds[i] : 0.0) + dk[i] * dkappa_dsj;
      }
    for (int k = 0; k < 3; ++k) {
      const int i = kPairs[k][0], j = kPairs[k][1];
      const double ssum = s[i][l] + s[j][l];
      b.csym[k][l] = 0.5 * (1.0 + ssum / (r[i] + r[j]));
      b.canti[k][l] = (h[i] + h[j]) / (std::abs(ssum) > 1e-12 ? ssum : 1e-12);
    }
  }
  for (int l = 0; l < lanes; ++l)
    if (exact[l] != 0.0) exactVolumeSpectrumLane(b, l, c[l]);
}

}  // namespace

SOFTAFFORD_PD_BATCH_KERNEL(volumeSpectrum3Batch, VolumeSpectrum3Batch, spectrumLanes)

}  // namespace softafford::pd
