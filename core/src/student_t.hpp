// Student's t distribution: the two-sided tail probability of a t statistic, through the
// regularized incomplete beta function (no Boost here). Used by `softafford compare`.
#pragma once

namespace softafford::core {

/// The regularized incomplete beta function I_x(a, b) = B(x; a, b) / B(a, b), for
/// 0 <= x <= 1 and a, b > 0 (Lentz's continued fraction, Numerical Recipes 6.4; relative
/// accuracy about 1e-14 for a, b up to ~1e3; the log-gamma difference of its prefactor loses
/// about max(a, b) * 1e-16 relative beyond). Throws std::invalid_argument outside that domain.
double regularizedIncompleteBeta(double a, double b, double x);

/// Two-sided p = P(|T| >= |t|) for T ~ Student's t with `degrees_of_freedom` > 0 (need not be
/// an integer: Welch's df is not). p = I_{df/(df+t^2)}(df/2, 1/2); 1 at t = 0, 0 for |t| = inf.
/// Throws std::invalid_argument for df <= 0 or a NaN argument.
double studentTTwoSidedP(double t, double degrees_of_freedom);

}  // namespace softafford::core
