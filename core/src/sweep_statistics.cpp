#include "sweep_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "student_t.hpp"

namespace softafford::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
    syy += (y[k] - my) * (y[k] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

}  // namespace

std::vector<double> averageRanks(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> ranks(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;  // ranks i+1..j+1
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
    i = j + 1;
  }
  return ranks;
}

SweepStatistics sweepStatistics(const std::vector<double>& affordance,
                                const std::vector<double>& strain) {
  SweepStatistics s;
  s.n = static_cast<int>(std::min(affordance.size(), strain.size()));
  s.spearman_rho = s.spearman_p = s.fit_a = s.fit_b = s.fit_rmse = kNaN;
  if (s.n >= 3) {
    s.spearman_rho = pearson(averageRanks(affordance), averageRanks(strain));
    if (std::isfinite(s.spearman_rho)) {
      const double r2 = s.spearman_rho * s.spearman_rho;
      s.spearman_p =
          r2 >= 1.0 ? 0.0
                    : studentTTwoSidedP(s.spearman_rho * std::sqrt((s.n - 2) / (1 - r2)), s.n - 2);
    }
  }
  // strain = a x + b with x = 1 / affordance.
  std::vector<double> x, y;
  for (int k = 0; k < s.n; ++k)
    if (affordance[k] != 0) x.push_back(1.0 / affordance[k]), y.push_back(strain[k]);
  if (x.size() >= 2) {
    const double m = static_cast<double>(x.size());
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / m;
    const double my = std::accumulate(y.begin(), y.end(), 0.0) / m;
    double sxy = 0, sxx = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      sxy += (x[k] - mx) * (y[k] - my);
      sxx += (x[k] - mx) * (x[k] - mx);
    }
    s.fit_a = sxx > 0 ? sxy / sxx : 0.0;
    s.fit_b = my - s.fit_a * mx;
    double ss = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double r = y[k] - (s.fit_a * x[k] + s.fit_b);
      ss += r * r;
    }
    s.fit_rmse = std::sqrt(ss / m);
  }
  return s;
}

}  // namespace softafford::core
