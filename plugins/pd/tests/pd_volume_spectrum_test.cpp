// The volume projection in singular-value space (volume_spectrum.hpp): on the constraint for
// every stretch up to det F 10, the closest point against a brute-force search of the
// constraint surface, and dh/ds against central differences on both sides of the root switch.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "volume_spectrum.hpp"

namespace softafford::pd {
namespace {

template <int K>
using Vec = Eigen::Matrix<double, K, 1>;

// Singular values log-uniform in [0.02, 10] with prod <= 10; one in four with two nearly
// equal and (if `isotropic`) one in eight isotropic (where several KKT points exist).
template <int K>
Vec<K> randomStretch(std::mt19937_64& rng, bool isotropic = true) {
  std::uniform_real_distribution<double> u(std::log(0.02), std::log(10.0)), v(0.0, 1.0);
  for (;;) {
    Vec<K> s;
    for (int k = 0; k < K; ++k) s(k) = std::exp(u(rng));
    const double kind = v(rng);
    if (kind < 0.125 && isotropic)
      s.setConstant(s(0));
    else if (kind < 0.375)
      s(1) = s(0) * (1.0 + 1e-3 * v(rng));
    if (s.prod() <= 10.0) return s;
  }
}

template <int K>
double logProductError(const Vec<K>& h, double c) {
  double log_p = 0.0;
  for (int k = 0; k < K; ++k) log_p += std::log(h(k));
  return std::abs(log_p - std::log(c));
}

// The closest point of prod x = c to s by search alone: x_K = c / prod of the others, the
// others on a log grid over [c / prod_{j != i} s_j, s_i] (c < prod s) or [s_i, c / ...]
// widened by e in each direction, then compass search from the four best grid points.
template <int K>
double bruteForceDistance(const Vec<K>& s, double c) {
  constexpr int N = K == 2 ? 4000 : 160;
  double lo[K], step[K];
  for (int i = 0; i < K - 1; ++i) {
    const double other = s.prod() / s(i);
    const double a = std::log(std::min(s(i), c / other)) - 1.0;
    const double b = std::log(std::max(s(i), c / other)) + 1.0;
    lo[i] = a;
    step[i] = (b - a) / (N - 1);
  }
  auto distance = [&](const double* y) {
    double rest = std::log(c), d = 0.0;
    for (int i = 0; i < K - 1; ++i) {
      rest -= y[i];
      d += std::pow(std::exp(y[i]) - s(i), 2);
    }
    return d + std::pow(std::exp(rest) - s(K - 1), 2);
  };
  struct Start {
    double d, y[K];
  };
  Start best[4];
  for (Start& b : best) b.d = 1e300;
  const int cells = K == 2 ? N : N * N;
  for (int cell = 0; cell < cells; ++cell) {
    Start p;
    p.y[0] = lo[0] + (cell % N) * step[0];
    if (K == 3) p.y[1] = lo[1] + (cell / N) * step[1];
    p.d = distance(p.y);
    if (p.d >= best[3].d) continue;
    int k = 3;
    for (; k > 0 && best[k - 1].d > p.d; --k) best[k] = best[k - 1];
    best[k] = p;
  }
  double result = 1e300;
  for (Start p : best) {
    double h = step[0];
    while (h > 1e-13) {
      bool moved = false;
      for (int i = 0; i < K - 1; ++i)
        for (double sign : {1.0, -1.0}) {
          Start q = p;
          q.y[i] += sign * h;
          q.d = distance(q.y);
          if (q.d < p.d) p = q, moved = true;
        }
      if (!moved) h *= 0.5;
    }
    result = std::min(result, p.d);
  }
  return result;
}

template <int K>
void reachesTheConstraint(int samples) {
  std::mt19937_64 rng(K);
  double worst = 0.0, worst_plus = 0.0, worst_below_2 = 0.0;
  int most = 0, exact_path = 0;
  for (int n = 0; n < samples; ++n) {
    const Vec<K> s = randomStretch<K>(rng);
    const VolumeSpectrum<K> sp = volumeSpectrum<K>(s, 1.0, 1.0, false);
    const double error = logProductError<K>(sp.h, 1.0);
    worst = std::max(worst, error);
    if (s.prod() <= 2.0) worst_below_2 = std::max(worst_below_2, error);
    most = std::max(most, sp.iterations);
    if (plusRootsAreExact(s.prod(), 1.0)) continue;
    ++exact_path;
    // Negative control: the plus roots alone (the former projection) on the same stretch.
    const double kappa = solveKappa<K>(s, 1.0);
    Vec<K> plus;
    for (int k = 0; k < K; ++k)
      plus(k) = 0.5 * (s(k) + std::sqrt(std::max(s(k) * s(k) + 4.0 * kappa, 0.0)));
    worst_plus = std::max(worst_plus, logProductError<K>(plus, 1.0));
  }
  std::printf(
      "K=%d: %d stretches (%d below half the product): worst |log(prod h / c)| %.2e "
      "(det <= 2: %.2e), at most %d evaluations; plus roots alone: %.2e\n",
      K, samples, exact_path, worst, worst_below_2, most, worst_plus);
  EXPECT_LE(worst, 1e-12);     // measured 2D 1.8e-13, 3D 8.7e-14; bound 1e-12 (the issue's)
  EXPECT_LE(most, 40);         // measured 2D 28, 3D 31 evaluations
  EXPECT_GT(worst_plus, 0.3);  // measured 1.6 (2D and 3D): the former projection fails
  EXPECT_GT(exact_path, samples / 10);
}

TEST(PdVolumeSpectrum, ReachesTheConstraintForEveryStretchUpToDetTen) {
  reachesTheConstraint<2>(1000000);
  reachesTheConstraint<3>(1000000);
}

// Stretches of 3D's hard region: below half the product, the two smallest singular values in
// (1.3, 3) apart by 0 to 100% (where prod h can fall along the KKT curve and two local minima
// exist), the largest up to 4 times larger.
Vec<3> foldStretch(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> v(0.0, 1.0);
  for (;;) {
    Vec<3> s = Vec<3>::Constant(1.3 * std::pow(3.0 / 1.3, v(rng)));
    s(1) *= 1.0 + std::pow(10.0, -4.0 * v(rng)) * v(rng);
    s(2) *= 1.0 + 3.0 * v(rng) * v(rng);
    if (!plusRootsAreExact(s.prod(), 1.0)) return s;
  }
}

// Worst (ours - brute force) / (1 + brute force) of the squared distances over `samples`
// stretches from `next` (> 0: the search found a closer point of the constraint, c = 1).
template <int K, class Next>
double closestPoint(const char* what, int samples, Next&& next) {
  double worst = -1.0;
  int below_half = 0;
  for (int n = 0; n < samples; ++n) {
    const Vec<K> s = next();
    const VolumeSpectrum<K> sp = volumeSpectrum<K>(s, 1.0, 1.0, false);
    const double ours = (sp.h - s).squaredNorm(), brute = bruteForceDistance<K>(s, 1.0);
    below_half += !plusRootsAreExact(s.prod(), 1.0);
    worst = std::max(worst, (ours - brute) / (1.0 + brute));
  }
  std::printf(
      "K=%d %s: %d stretches (%d below half the product): worst (ours - brute force) / "
      "(1 + brute force) %.2e\n",
      K, what, samples, below_half, worst);
  EXPECT_GT(below_half, samples / 10) << what;
  return worst;
}

TEST(PdVolumeSpectrum, IsTheClosestPointAgainstABruteForceSearch) {
  std::mt19937_64 rng(12);
  EXPECT_LE(closestPoint<2>("random", 3000, [&] { return randomStretch<2>(rng); }),
            1e-12);  // measured 6.5e-16
  EXPECT_LE(closestPoint<3>("random", 3000, [&] { return randomStretch<3>(rng); }),
            1e-12);  // measured 4.6e-16
  EXPECT_LE(closestPoint<3>("fold", 3000, [&] { return foldStretch(rng); }),
            1e-12);  // measured 5.6e-16
}

TEST(PdVolumeSpectrum, ThePlusRootsAloneAreNotTheClosestPointForAnIsotropicExpansion) {
  // s = 1.95 (1, 1, 1): the plus roots give the uniform shrink h = (1, 1, 1) (on the
  // constraint, a KKT point), but collapsing one axis is closer: t (1.95 - t)^2 = 1.
  const Vec<3> s = Vec<3>::Constant(1.95);
  const VolumeSpectrum<3> sp = volumeSpectrum<3>(s, 1.0, 1.0, false);
  const double brute = bruteForceDistance<3>(s, 1.0);
  EXPECT_NEAR((sp.h - s).squaredNorm(), brute, 1e-12);
  EXPECT_EQ(sp.minus, 0);  // the first of the equal singular values collapses
  // The KKT point with h_0 = t on the minus root: h_1 = h_2 = 1.95 - t, t (1.95 - t)^2 = 1.
  EXPECT_NEAR(sp.h(1), 1.95 - sp.h(0), 1e-14);
  EXPECT_NEAR(sp.h(2), 1.95 - sp.h(0), 1e-14);
  EXPECT_NEAR(sp.h(0) * std::pow(1.95 - sp.h(0), 2), 1.0, 1e-14);
  EXPECT_LT(sp.h(0), 0.5 * 1.95);
  const double uniform = (Vec<3>::Ones() - s).squaredNorm();
  std::printf("uniform shrink %.4f, collapse of one axis %.4f (brute force %.4f)\n", uniform,
              (sp.h - s).squaredNorm(), brute);
  EXPECT_GT(uniform - brute, 0.03);  // measured 0.034: the former answer was not the closest
}

// Central differences of h(s) against Jh on stretches below half the product, both branches;
// points within a step of a switch between two local minima (h jumps) are left out. No
// isotropic stretches: with a minus root the projection jumps there (which axis collapses).
template <int K>
void derivative(int samples) {
  std::mt19937_64 rng(20 + K);
  double worst[2] = {0.0, 0.0};
  int tested[2] = {0, 0}, jumps = 0;
  for (int n = 0; n < samples; ++n) {
    const Vec<K> s = randomStretch<K>(rng, false);
    if (plusRootsAreExact(s.prod(), 1.0)) continue;
    const VolumeSpectrum<K> sp = volumeSpectrum<K>(s, 1.0, 1.0, true);
    const double eps = 1e-7 * s.minCoeff();
    Eigen::Matrix<double, K, K> fd;
    bool jump = false;
    for (int j = 0; j < K; ++j) {
      Vec<K> sp_plus = s, sp_minus = s;
      sp_plus(j) += eps;
      sp_minus(j) -= eps;
      const Vec<K> a = volumeSpectrum<K>(sp_plus, 1.0, 1.0, false).h;
      const Vec<K> b = volumeSpectrum<K>(sp_minus, 1.0, 1.0, false).h;
      jump = jump || (a - b).norm() > 1e-3 * s.maxCoeff();
      fd.col(j) = (a - b) / (2.0 * eps);
    }
    if (jump) {
      ++jumps;
      continue;
    }
    const int side = sp.minus >= 0 ? 1 : 0;
    ++tested[side];
    const double error = (sp.Jh - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
    worst[side] = std::max(worst[side], error);
  }
  std::printf(
      "K=%d: dh/ds against differences: plus roots %d, worst %.2e; one minus root %d, "
      "worst %.2e; %d at a switch left out\n",
      K, tested[0], worst[0], tested[1], worst[1], jumps);
  EXPECT_GT(tested[0], 50);
  EXPECT_GT(tested[1], 50);
  EXPECT_LE(jumps, samples / 100);
  EXPECT_LE(worst[0], 1e-6);  // measured 2D 4.1e-9, 3D 3.5e-8
  EXPECT_LE(worst[1], 5e-6);  // measured 2D 6.7e-8, 3D 7.1e-7
}

TEST(PdVolumeSpectrum, DerivativeMatchesDifferencesOnBothBranches) {
  derivative<2>(20000);
  derivative<3>(20000);
}

}  // namespace
}  // namespace softafford::pd
