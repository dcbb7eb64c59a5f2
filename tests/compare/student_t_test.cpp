// The t distribution's two-sided p against published t-table values and closed forms, and
// the regularized incomplete beta function against its analytic special cases.
#include "student_t.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace softafford::core {
namespace {

TEST(IncompleteBeta, AnalyticSpecialCases) {
  for (double x : {0.0, 1e-6, 0.1, 0.37, 0.5, 0.81, 0.999, 1.0}) {
    EXPECT_NEAR(regularizedIncompleteBeta(1.0, 1.0, x), x, 1e-14) << x;
    EXPECT_NEAR(regularizedIncompleteBeta(3.5, 1.0, x), std::pow(x, 3.5), 1e-14) << x;
    EXPECT_NEAR(regularizedIncompleteBeta(1.0, 4.0, x), 1.0 - std::pow(1.0 - x, 4.0), 1e-14) << x;
    // I_x(1/2, 1/2) = (2/pi) asin(sqrt(x)), the arcsine distribution.
    EXPECT_NEAR(regularizedIncompleteBeta(0.5, 0.5, x),
                2.0 / std::numbers::pi * std::asin(std::sqrt(x)), 1e-13)
        << x;
  }
  // The symmetry I_x(a, b) = 1 - I_{1-x}(b, a) on a case that takes the other branch.
  EXPECT_NEAR(regularizedIncompleteBeta(2.5, 3.5, 0.3) + regularizedIncompleteBeta(3.5, 2.5, 0.7),
              1.0, 1e-14);
  // scipy.stats.beta.cdf(0.3, 2.5, 3.5) = 0.29675298929566646 (an independent implementation).
  EXPECT_NEAR(regularizedIncompleteBeta(2.5, 3.5, 0.3), 0.29675298929566646, 1e-13);
}

TEST(IncompleteBeta, RejectsOutsideItsDomain) {
  EXPECT_THROW(regularizedIncompleteBeta(0.0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(regularizedIncompleteBeta(1.0, -1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(regularizedIncompleteBeta(1.0, 1.0, 1.5), std::invalid_argument);
  EXPECT_THROW(regularizedIncompleteBeta(1.0, 1.0, std::nan("")), std::invalid_argument);
}

// Two-sided critical values of a t table (Student's t, two tails): t_{0.975, 10} = 2.228,
// t_{0.995, 10} = 3.169, t_{0.975, 1} = 12.706, t_{0.975, 30} = 2.042, t_{0.9995, 20} = 3.850.
// The table rounds t to 3 decimals, which moves p by up to ~2e-5 relative to the exact 0.05;
// measured (scipy agrees): 0.0500118, 0.0100046, 0.0500080, 0.0500287, 0.000998871; bound 1e-4
// absolute at p = 0.05, 2e-5 at 0.01, 2e-6 at 0.001.
TEST(StudentT, TwoSidedPMatchesPublishedTable) {
  EXPECT_NEAR(studentTTwoSidedP(2.228, 10.0), 0.05, 1e-4);
  EXPECT_NEAR(studentTTwoSidedP(-2.228, 10.0), 0.05, 1e-4);  // symmetric
  EXPECT_NEAR(studentTTwoSidedP(3.169, 10.0), 0.01, 2e-5);
  EXPECT_NEAR(studentTTwoSidedP(12.706, 1.0), 0.05, 1e-4);
  EXPECT_NEAR(studentTTwoSidedP(2.042, 30.0), 0.05, 1e-4);
  EXPECT_NEAR(studentTTwoSidedP(3.850, 20.0), 0.001, 2e-6);
  // scipy.stats.t.sf (an independent implementation), the values unrounded:
  // 2 sf(2.228, 10) = 0.05001177181711133, 2 sf(2.0, 2.5) = 0.157391495757966,
  // 2 sf(40, 3) = 3.438068078915854e-05.
  EXPECT_NEAR(studentTTwoSidedP(2.228, 10.0), 0.05001177181711133, 1e-13);
  EXPECT_NEAR(studentTTwoSidedP(2.0, 2.5), 0.157391495757966, 1e-13);
  EXPECT_NEAR(studentTTwoSidedP(40.0, 3.0) / 3.438068078915854e-05, 1.0, 1e-10);
  // A negative control: the same t with df one smaller is outside the table bound.
  EXPECT_GT(std::fabs(studentTTwoSidedP(2.228, 9.0) - 0.05), 1e-3);
}

TEST(StudentT, ClosedFormsForOneAndTwoDegreesOfFreedom) {
  for (double t : {0.0, 0.3, 1.0, 2.5, 10.0, 1e3}) {
    // df = 1 (Cauchy): p = 1 - (2/pi) atan|t|; df = 2: p = 1 - |t| / sqrt(2 + t^2).
    EXPECT_NEAR(studentTTwoSidedP(t, 1.0), 1.0 - 2.0 / std::numbers::pi * std::atan(t), 1e-13) << t;
    EXPECT_NEAR(studentTTwoSidedP(t, 2.0), 1.0 - t / std::sqrt(2.0 + t * t), 1e-13) << t;
  }
  EXPECT_EQ(studentTTwoSidedP(0.0, 7.3), 1.0);
  EXPECT_EQ(studentTTwoSidedP(INFINITY, 7.3), 0.0);
}

TEST(StudentT, LargeDegreesOfFreedomTendToTheNormal) {
  // Normal: 2 (1 - Phi(1.959964)) = 0.05. With df = 1e6 the t tail is larger by about
  // (t^4 + 2 t^2) / (4 df) relative, i.e. 5.5e-6 (scipy: 0.05000027548810367). The
  // log-gamma difference in I_x's prefactor loses about df * 1e-16 relative: measured error
  // 1.0e-11 at df = 1e6 (bound 5e-11) and 1.7e-9 at df = 1e9 (bound 5e-9).
  EXPECT_NEAR(studentTTwoSidedP(1.959964, 1e6), 0.05000027548810367, 5e-11);
  EXPECT_NEAR(studentTTwoSidedP(1.959964, 1e6), std::erfc(1.959964 / std::sqrt(2.0)), 1e-6);
  EXPECT_NEAR(studentTTwoSidedP(3.0, 1e9), std::erfc(3.0 / std::sqrt(2.0)), 5e-9);
  EXPECT_NEAR(studentTTwoSidedP(3.0, INFINITY), std::erfc(3.0 / std::sqrt(2.0)), 1e-15);
  // Far tails with t^2 < df (the sweep's Spearman test: n = 237, rho = -0.692): the
  // complement 1 - I_{1-x}(1/2, df/2) cancelled to exactly 0 here. scipy 1.10 2 sf(t, df):
  // 3.9658434962599496e-35 and 8.594825129118664e-07 (measured ratio errors 4.1e-14, 1.1e-13).
  EXPECT_NEAR(studentTTwoSidedP(14.7, 235.0) / 3.9658434962599496e-35, 1.0, 1e-12);
  EXPECT_NEAR(studentTTwoSidedP(5.0, 400.0) / 8.594825129118664e-07, 1.0, 1e-12);
  // df = 100 (scipy: 2 sf(3, 100) = 0.0034079153433294513).
  EXPECT_NEAR(studentTTwoSidedP(3.0, 100.0), 0.0034079153433294513, 1e-14);
  // ... and df = 5 is far from the normal (the heavy tails): p(3, 5) = 0.0301 against 0.0027.
  EXPECT_GT(studentTTwoSidedP(3.0, 5.0), 10.0 * std::erfc(3.0 / std::sqrt(2.0)));
}

TEST(StudentT, RejectsBadArguments) {
  EXPECT_THROW(studentTTwoSidedP(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(studentTTwoSidedP(std::nan(""), 3.0), std::invalid_argument);
}

}  // namespace
}  // namespace softafford::core
