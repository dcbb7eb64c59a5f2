// Welch's unequal-variances t-test of two samples (used by `softafford compare --vs`).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace softafford::core {

/// The outcome of a two-sided Welch test of mean(a) = mean(b).
struct WelchResult {
  int n_a = 0, n_b = 0;
  double mean_a = 0.0, mean_b = 0.0;
  double sd_a = 0.0, sd_b = 0.0;  ///< sample standard deviations (n - 1 in the denominator)
  /// t = (mean_a - mean_b) / sqrt(s_a^2/n_a + s_b^2/n_b); df by Welch-Satterthwaite:
  /// (s_a^2/n_a + s_b^2/n_b)^2 / ((s_a^2/n_a)^2/(n_a-1) + (s_b^2/n_b)^2/(n_b-1)); p two-sided.
  /// All three empty when both samples have zero variance (the test is undefined); `note`
  /// then says so.
  std::optional<double> t, degrees_of_freedom, p;
  std::string note;
};

/// Welch's t-test. Throws std::invalid_argument when a sample has fewer than 2 values or a
/// value is not finite.
WelchResult welchTest(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace softafford::core
