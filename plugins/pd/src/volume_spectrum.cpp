#include "volume_spectrum.hpp"

#include "batched_volume_spectrum3.hpp"

// The exact closest point of s onto prod h = c when c < prod(s) / 2.
//
// Every KKT point has h_i^2 - s_i h_i = mu for all i (one multiplier mu < 0 here), and at most
// one minus root, at the smallest s_m: two minus roots make the Lagrangian's Hessian diag(r_i /
// h_i) negative on a tangent direction, and a minus root at s_i > s_m would be smaller than the
// plus root at s_m (h ordered unlike s, which a swap improves). So the KKT points lie on one
// curve, parametrised by t = h_m > 0: mu = t (t - s_m), h_j = (s_j + r_j) / 2 for j != m with
// r_j = sqrt(s_j^2 - s_m^2 + (s_m - 2 t)^2) > 0 (written without cancellation); t < s_m / 2 is
// the minus root of s_m, t >= s_m / 2 its plus root. Along the curve
//   F(t) = log prod h - log c,   dF / dlog t = 1 - sum_{j != m} t (s_m - 2 t) / (r_j h_j),
// and a root of F is a local minimum of the distance iff F increases through it (the
// second-order condition, bordered Hessian, reduces to dF/dlog t > 0). Since r_j >= s_m - 2 t
// and h_j >= s_m - t, dF/dlog t >= 1 - (K - 1) t / (s_m - t) > 0 on t < s_m / K, and it is
// positive for t >= s_m / 2: in 2D F is increasing everywhere (one KKT point); in 3D it can
// fall on (s_m / 3, s_m / 2) (equal s: prod h = t (s - t)^2 there), giving up to two local
// minima (for s = (1, 1, 1), c in (1/8, 4/27) both the collapse of one axis and the uniform
// shrink are local minima). The roots are found by safeguarded Newton on brackets: [t0, s_m]
// in 2D; in 3D [t0, s_m / 3], kGrid cells on (s_m / 3, s_m / 2) and [s_m / 2, s_m], t0 = c /
// prod_{j != m} s_j <= the first root (h_j <= s_j there). Of the increasing roots the one
// nearest to s is taken. A cell holding two roots (c within a grid cell of a local extremum of
// prod h) would be missed; against a brute-force search on random stretches and on ones aimed
// at that region (pd_volume_spectrum_test) none was.

namespace softafford::pd {

namespace {

constexpr int kGrid = 16;  // cells on (s_m / 3, s_m / 2) in 3D

template <int K>
struct KktCurve {
  Eigen::Matrix<double, K, 1> s;
  int m = 0;
  double log_c = 0.0;

  double root(int j, double u) const {
    return std::sqrt(std::max((s(j) - s(m)) * (s(j) + s(m)) + u * u, 1e-300));
  }
  // F(t) and dF / dlog t.
  void eval(double t, double& F, double& dF) const {
    const double u = s(m) - 2.0 * t;
    double log_g = std::log(t), sum = 0.0;
    for (int j = 0; j < K; ++j) {
      if (j == m) continue;
      const double r = root(j, u);
      const double h = 0.5 * (s(j) + r);
      log_g += std::log(h);
      sum += t * u / (r * h);
    }
    F = log_g - log_c;
    dF = 1.0 - sum;
  }
  // h and r = 2 h - s at t.
  void point(double t, Eigen::Matrix<double, K, 1>& h, Eigen::Matrix<double, K, 1>& r) const {
    const double u = s(m) - 2.0 * t;
    for (int j = 0; j < K; ++j) {
      if (j == m) continue;
      r(j) = root(j, u);
      h(j) = 0.5 * (s(j) + r(j));
    }
    h(m) = t;
    r(m) = -u;
  }
};

// The root of F in [a, b] (F(a) < 0 <= F(b)): Newton in log t from the secant point, bisection
// (in log t) whenever a step would leave the bracket.
template <int K>
double solveOnBracket(const KktCurve<K>& curve, double a, double Fa, double b, double Fb,
                      int& evaluations) {
  double lo = std::log(a), hi = std::log(b);
  double tau = Fb - Fa > 0.0 ? lo - Fa * (hi - lo) / (Fb - Fa) : 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    double F = 0.0, dF = 0.0;
    curve.eval(std::exp(tau), F, dF);
    ++evaluations;
    if (std::abs(F) <= 1e-15) break;
    (F < 0.0 ? lo : hi) = tau;
    double next = tau - F / dF;
    if (!(dF > 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - tau) <= 1e-15 * std::max(1.0, std::abs(tau));
    tau = next;
    if (converged || hi - lo <= 1e-15 * std::max(1.0, std::abs(tau))) break;
  }
  return std::exp(tau);
}

template <int K>
void spectrumDerivative(VolumeSpectrum<K>& sp, int m) {
  // Implicit differentiation of h_i^2 - s_i h_i = mu, sum log h_i = log c: dh_i = (h_i ds_i +
  // dmu) / r_i (signed r), dmu = -sum_j (ds_j / r_j) / sum_k 1 / (h_k r_k); multiplied through
  // by r_m, which vanishes at the switch t = s_m / 2 where the curve itself is smooth.
  double others = 0.0;
  for (int k = 0; k < K; ++k)
    if (k != m) others += 1.0 / (sp.h(k) * sp.r(k));
  const double den = 1.0 / sp.h(m) + sp.r(m) * others;
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) {
      if (i == m && j == m) {
        sp.Jh(i, j) = sp.h(m) * others / den;
      } else if (i == m || j == m) {
        sp.Jh(i, j) = -1.0 / (sp.r(i == m ? j : i) * den);
      } else {
        sp.Jh(i, j) = (i == j ? sp.h(i) / sp.r(i) : 0.0) - sp.r(m) / (sp.r(i) * sp.r(j) * den);
      }
    }
}

}  // namespace

template <int K>
void exactVolumeSpectrum(VolumeSpectrum<K>& sp, double c, bool derivative) {
  KktCurve<K> curve;
  curve.s = sp.s;
  for (int k = 1; k < K; ++k)
    if (sp.s(k) < sp.s(curve.m)) curve.m = k;
  curve.log_c = std::log(c);
  const double sm = sp.s(curve.m);
  double others = 1.0;
  for (int k = 0; k < K; ++k)
    if (k != curve.m) others *= sp.s(k);
  double t[kGrid + 3], F[kGrid + 3], dF = 0.0;
  int n = 0;
  t[n++] = c / others;  // < s_m / 2 as c < prod(s) / 2
  if constexpr (K == 3)
    for (int k = 0; k <= kGrid; ++k) {
      const double q = sm / 3.0 + k * (sm / 6.0) / kGrid;
      if (q > t[0]) t[n++] = q;
    }
  t[n++] = sm;
  sp.iterations = 0;
  for (int k = 0; k < n; ++k, ++sp.iterations) curve.eval(t[k], F[k], dF);
  double best_t = -1.0, best = 0.0;
  Eigen::Matrix<double, K, 1> h, r;
  for (int k = 0; k + 1 < n; ++k) {
    if (!(F[k] < 0.0 && F[k + 1] >= 0.0)) continue;  // only increasing roots are minima
    const double root = solveOnBracket(curve, t[k], F[k], t[k + 1], F[k + 1], sp.iterations);
    curve.point(root, h, r);
    const double distance = (h - sp.s).squaredNorm();
    if (best_t < 0.0 || distance < best) best_t = root, best = distance;
  }
  curve.point(best_t, sp.h, sp.r);
  sp.minus = sp.r(curve.m) < 0.0 ? curve.m : -1;
  if (derivative) spectrumDerivative(sp, curve.m);
}

template void exactVolumeSpectrum<2>(VolumeSpectrum<2>&, double, bool);
template void exactVolumeSpectrum<3>(VolumeSpectrum<3>&, double, bool);

void exactVolumeSpectrumLane(VolumeSpectrum3Batch& b, int l, double c) {
  VolumeSpectrum<3> sp;
  for (int k = 0; k < 3; ++k) sp.s(k) = b.s[k][l];
  exactVolumeSpectrum<3>(sp, c, true);
  constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int k = 0; k < 3; ++k) {
    b.h[k][l] = sp.h(k);
    b.r[k][l] = sp.r(k);
    for (int j = 0; j < 3; ++j) b.Jh[k * 3 + j][l] = sp.Jh(k, j);
    const int i = kPairs[k][0], j = kPairs[k][1];
    b.csym[k][l] = pairSymmetric(sp.s(i), sp.s(j), sp.r(i), sp.r(j));
    const double ssum = sp.s(i) + sp.s(j);
    b.canti[k][l] = (sp.h(i) + sp.h(j)) / (std::abs(ssum) > 1e-12 ? ssum : 1e-12);
  }
}

}  // namespace softafford::pd
