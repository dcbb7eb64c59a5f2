// Welch's t-test against a hand-computed example and scipy's ttest_ind(equal_var=False).
#include "welch_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace softafford::core {
namespace {

// A = {20, 22, 19, 21, 23}: mean 21, s^2 = 10/4 = 2.5, s^2/n = 0.5.
// B = {25, 27, 24, 26, 30, 28}: mean 80/3, s^2 = (70/3)/5 = 14/3, s^2/n = 7/9.
// t = (21 - 80/3) / sqrt(0.5 + 7/9) = -17/3 / sqrt(23/18) = -5.0130265;
// df = (23/18)^2 / (0.5^2/4 + (7/9)^2/5) = 8.8982338.
// scipy.stats.ttest_ind(A, B, equal_var=False): t = -5.013026509266504,
// p = 0.0007513998196178899.
const std::vector<double> kA = {20, 22, 19, 21, 23};
const std::vector<double> kB = {25, 27, 24, 26, 30, 28};

TEST(WelchTest, HandComputedExample) {
  const WelchResult r = welchTest(kA, kB);
  EXPECT_EQ(r.n_a, 5);
  EXPECT_EQ(r.n_b, 6);
  EXPECT_DOUBLE_EQ(r.mean_a, 21.0);
  EXPECT_NEAR(r.mean_b, 80.0 / 3.0, 1e-13);
  EXPECT_NEAR(r.sd_a, std::sqrt(2.5), 1e-13);
  EXPECT_NEAR(r.sd_b, std::sqrt(14.0 / 3.0), 1e-13);
  ASSERT_TRUE(r.t && r.degrees_of_freedom && r.p);
  EXPECT_NEAR(*r.t, -17.0 / 3.0 / std::sqrt(23.0 / 18.0), 1e-12);
  EXPECT_NEAR(*r.t, -5.013026509266504, 1e-12);
  const double df = (23.0 / 18.0) * (23.0 / 18.0) / (0.25 / 4.0 + 49.0 / 81.0 / 5.0);
  EXPECT_NEAR(*r.degrees_of_freedom, df, 1e-12);
  EXPECT_NEAR(*r.degrees_of_freedom, 8.898233809924305, 1e-12);
  EXPECT_NEAR(*r.p, 0.0007513998196178899, 1e-15);
  // Negative control: the pooled-variance Student test (scipy equal_var=True: t = -4.8627,
  // p = 8.925e-4) is far outside the bound.
  EXPECT_GT(std::fabs(*r.p - 0.0008925399476383749), 1e-4);
}

TEST(WelchTest, SwappingTheGroupsFlipsTOnly) {
  const WelchResult ab = welchTest(kA, kB), ba = welchTest(kB, kA);
  EXPECT_DOUBLE_EQ(*ab.t, -*ba.t);
  EXPECT_DOUBLE_EQ(*ab.degrees_of_freedom, *ba.degrees_of_freedom);
  EXPECT_DOUBLE_EQ(*ab.p, *ba.p);
}

TEST(WelchTest, OneConstantGroupStillTests) {
  // s_a = 0: t = (mean_a - mean_b) / (s_b / sqrt(n_b)), df = n_b - 1 (a one-sample test).
  const WelchResult r = welchTest({2.0, 2.0, 2.0}, {1.0, 2.0, 3.0, 4.0});
  ASSERT_TRUE(r.t);
  EXPECT_NEAR(*r.t, (2.0 - 2.5) / (std::sqrt(5.0 / 3.0) / 2.0), 1e-13);
  EXPECT_NEAR(*r.degrees_of_freedom, 3.0, 1e-13);
}

TEST(WelchTest, UndefinedWithoutVarianceAndRejectsSmallGroups) {
  const WelchResult r = welchTest({1.0, 1.0}, {2.0, 2.0});
  EXPECT_FALSE(r.t || r.degrees_of_freedom || r.p);
  EXPECT_NE(r.note.find("zero variance"), std::string::npos);
  EXPECT_THROW(welchTest({1.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(welchTest({1.0, 2.0}, {}), std::invalid_argument);
  EXPECT_THROW(welchTest({1.0, NAN}, {1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace softafford::core
