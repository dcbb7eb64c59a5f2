#include "student_t.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace softafford::core {
namespace {

/// The continued fraction of I_x(a, b) (modified Lentz). It converges quickly for
/// x < (a + 1) / (a + b + 2); the number of terms grows like sqrt(max(a, b)).
double betaContinuedFraction(double a, double b, double x) {
  constexpr int kMaxTerms = 200000;  // enough for a, b up to ~1e9
  constexpr double kEpsilon = 1e-15;
  constexpr double kTiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxTerms; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));  // even step
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));  // odd step
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) return h;
  }
  throw std::runtime_error("incomplete beta: continued fraction did not converge for a = " +
                           std::to_string(a) + ", b = " + std::to_string(b));
}

}  // namespace

double regularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0))
    throw std::invalid_argument("incomplete beta: expected a > 0, b > 0, 0 <= x <= 1");
  if (x == 0.0 || x == 1.0) return x;
  // x^a (1-x)^b / (a B(a, b)), in logarithms (B(a, b) overflows for large a, b).
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;  // I_x(a,b) = 1 - I_{1-x}(b,a)
}

double studentTTwoSidedP(double t, double degrees_of_freedom) {
  if (std::isnan(t) || !(degrees_of_freedom > 0.0))
    throw std::invalid_argument("Student's t: expected df > 0 and a number t");
  if (std::isinf(t)) return 0.0;
  if (std::isinf(degrees_of_freedom)) return std::erfc(std::fabs(t) / std::sqrt(2.0));
  const double t2 = t * t;
  // x = df / (df + t^2); for large |t| its complement t^2 / (df + t^2) keeps the precision.
  const double x = degrees_of_freedom / (degrees_of_freedom + t2);
  const double one_minus_x = t2 / (degrees_of_freedom + t2);
  if (x < 0.5) return regularizedIncompleteBeta(0.5 * degrees_of_freedom, 0.5, x);
  // The complement keeps the precision of a small t^2 / (df + t^2), but for a far tail with
  // many degrees of freedom (t = 14.7, df = 235: p = 4e-35) it is 1 minus a number that
  // rounds to 1: below 1e-3 (a relative error of 1e-13 there) p is computed directly.
  const double p = 1.0 - regularizedIncompleteBeta(0.5, 0.5 * degrees_of_freedom, one_minus_x);
  if (p > 1e-3) return p;
  return regularizedIncompleteBeta(0.5 * degrees_of_freedom, 0.5, x);
}

}  // namespace softafford::core
