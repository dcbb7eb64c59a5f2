// The statistics of the affordance validation sweep (paper Fig. 12): Spearman's rank
// correlation of the estimated affordance with the plant's final total strain energy, its
// p-value, and the reciprocal fit strain = a / affordance + b.
#pragma once

#include <vector>

namespace softafford::core {

/// Ranks 1..n of `x`, ties given their average rank.
std::vector<double> averageRanks(const std::vector<double>& x);

struct SweepStatistics {
  int n = 0;                    ///< pairs used
  double spearman_rho = 0;      ///< Pearson correlation of the average ranks; NaN for n < 3
  double spearman_p = 0;        ///< two-sided, t = rho sqrt((n-2)/(1-rho^2)) with n-2 dof
  double fit_a = 0, fit_b = 0;  ///< least squares of strain = a / affordance + b
  double fit_rmse = 0;          ///< RMS residual of that fit, strain's unit
};

/// Over the pairs (affordance[k], strain[k]); affordances must be non-zero for the fit (a
/// zero one is left out of the fit, not of the correlation). NaN fields when n is too small.
SweepStatistics sweepStatistics(const std::vector<double>& affordance,
                                const std::vector<double>& strain);

}  // namespace softafford::core
