// The volume constraint's projection in singular-value space: the closest h to s (all s > 0)
// with prod h = c, and its derivative dh/ds.
//
// KKT: h_i - s_i = mu / h_i, i.e. h_i = (s_i + r_i) / 2 with r_i = +-sqrt(s_i^2 + 4 mu) (the
// "plus" and "minus" roots). For c >= prod(s) / 2 every coordinate takes the plus root (a
// minus root h_m <= s_m / 2 with h_j <= s_j for the others gives prod h <= prod(s) / 2), and
// the product is increasing and concave in mu: solveKappa, Newton on mu. Below that (strong
// volume loss: det F > 2 c) the smallest singular value may need the minus root, and several
// KKT points can exist; exactVolumeSpectrum solves that case on the curve of KKT points
// parametrised by the smallest coordinate (see volume_spectrum.cpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace softafford::pd {

// log(1 + x): near the root of the Newton iteration below its argument is within 1e-3 of 1,
// where five terms of the series are exact to |x|^6 / 6 < 2e-19 (below the round-off of x)
// and much cheaper than std::log.
inline double log1pNear0(double x) {
  if (std::abs(x) >= 1e-3) return std::log1p(x);
  return x * (1.0 - x * (0.5 - x * (1.0 / 3.0 - x * (0.25 - 0.2 * x))));
}

/// The plus root h_i = (s_i + sqrt(s_i^2 + 4 kappa)) / 2 for every i is the closest point
/// (and the only KKT point) iff this holds; s_product = s_0 s_1 ... (left to right).
inline bool plusRootsAreExact(double s_product, double c) {
  return c >= 0.5 * s_product;
}

// The multiplier of the all-plus-roots KKT point: sum log h_i = log c (increasing, concave in
// kappa). `iterations` (optional): evaluations made.
template <int K>
double solveKappa(const Eigen::Matrix<double, K, 1>& s, double c, int* iterations = nullptr) {
  const double lower = -0.25 * s.cwiseAbs2().minCoeff();
  // First-order guess: sigma'_i ~ s_i + kappa / s_i.
  double kappa = (c / s.prod() - 1.0) / s.cwiseAbs2().cwiseInverse().sum();
  if (kappa <= lower) kappa = 0.5 * lower;
  int it = 0;
  for (; it < 60; ++it) {
    double product = 1.0, df = 0.0;
    for (int k = 0; k < K; ++k) {
      const double r = std::sqrt(std::max(s(k) * s(k) + 4.0 * kappa, 0.0));
      const double phi = 0.5 * (s(k) + r);
      product *= phi;
      df += 1.0 / (r * phi);
    }
    const double f = log1pNear0(product / c - 1.0);
    if (!std::isfinite(f) || !std::isfinite(df) || df <= 0.0) break;
    if (std::abs(f) <= 1e-15) break;
    double next = kappa - f / df;
    if (next <= lower) next = 0.5 * (kappa + lower);
    const double change = std::abs(next - kappa);
    kappa = next;
    if (change <= 1e-15 * std::abs(kappa)) break;
    // Quadratic convergence: from |f| <= 1e-8 this step leaves |f| near 1e-16, at round-off,
    // so the check of one more evaluation is skipped (measured on 1e5 random 2x2 stretches
    // in [0.05, 1.2]: the same worst |prod sigma' - c| of 1e-15, 3.1 instead of 3.9
    // evaluations).
    if (std::abs(f) <= 1e-8) break;
  }
  if (iterations) *iterations = it + 1;
  return kappa;
}

template <int K>
struct VolumeSpectrum {
  /// s: |singular values| (clamped below at 1e-9); h: projected; r = 2 h - s, signed: > 0 on
  /// the plus root, < 0 on the minus root (then |r| = sqrt(s^2 + 4 mu) as for the plus root).
  Eigen::Matrix<double, K, 1> s, h, r;
  Eigen::Matrix<double, K, K> Jh;  ///< dh/ds (if asked for)
  bool active = false;             ///< false: inside the band, h = s
  int minus = -1;                  ///< the coordinate on the minus root, -1 if none
  int iterations = 0;              ///< function evaluations of the multiplier's solve
};

/// The exact closest point for c < prod(s) / 2 (s > 0, already in sp.s): fills h, r, minus,
/// iterations and (if `derivative`) Jh. Defined for K = 2 and 3.
template <int K>
void exactVolumeSpectrum(VolumeSpectrum<K>& sp, double c, bool derivative);

/// (h_i - h_j) / (s_i - s_j) from r = 2 h - s, without cancellation: r_i - r_j = (s_i^2 -
/// s_j^2) / (r_i + r_j) when r_i, r_j have the same sign; for opposite signs (one minus root)
/// r_i - r_j itself has none (|s_i - s_j| is kept above 1e-12: the projection jumps between
/// branches at s_i = s_j there).
inline double pairSymmetric(double si, double sj, double ri, double rj) {
  if ((ri >= 0.0) == (rj >= 0.0)) return 0.5 * (1.0 + (si + sj) / (ri + rj));
  const double ds = si - sj;
  return 0.5 * (1.0 + (ri - rj) / (std::abs(ds) > 1e-12 ? ds : (ds < 0.0 ? -1e-12 : 1e-12)));
}

/// The projection of the signed singular values onto prod h = clamp(prod s, lo, hi)
/// (inactive inside the band lo < hi); Jh only if `derivative` (the local steps need h alone).
/// Inverted or degenerate elements (prod s <= 0) are restored towards the positive sheet: the
/// magnitudes are projected (not the exact closest point; see plugins/pd/README.md).
template <int K>
VolumeSpectrum<K> volumeSpectrum(const Eigen::Matrix<double, K, 1>& s_signed, double lo, double hi,
                                 bool derivative) {
  VolumeSpectrum<K> out;
  out.s = s_signed;
  const double p = s_signed.prod();
  if (lo < hi && p >= lo && p <= hi) return out;
  out.active = true;
  const double c = std::clamp(p, lo, hi);
  const Eigen::Matrix<double, K, 1> s = s_signed.cwiseAbs().cwiseMax(1e-9);
  out.s = s;
  double s_product = 1.0;
  for (int k = 0; k < K; ++k) s_product *= s(k);
  if (!plusRootsAreExact(s_product, c)) {
    exactVolumeSpectrum<K>(out, c, derivative);
    return out;
  }
  const double kappa = solveKappa<K>(s, c, &out.iterations);
  for (int k = 0; k < K; ++k) {
    out.r(k) = std::sqrt(std::max(s(k) * s(k) + 4.0 * kappa, 1e-300));
    out.h(k) = 0.5 * (s(k) + out.r(k));
  }
  if (!derivative) return out;
  // Jh = d h / d s including the dependence of kappa on s.
  Eigen::Matrix<double, K, 1> dphi_ds, dphi_dk;
  double denom = 0.0;
  for (int k = 0; k < K; ++k) {
    dphi_ds(k) = 0.5 * (1.0 + s(k) / out.r(k));
    dphi_dk(k) = 1.0 / out.r(k);
    denom += dphi_dk(k) / out.h(k);
  }
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) {
      const double dkappa_dsj = -(dphi_ds(j) / out.h(j)) / denom;
      out.Jh(i, j) = (i == j ? dphi_ds(i) : 0.0) + dphi_dk(i) * dkappa_dsj;
    }
  return out;
}

}  // namespace softafford::pd
