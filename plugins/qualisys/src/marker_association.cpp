#include "marker_association.hpp"

#include <algorithm>
#include <tuple>

namespace softafford::qualisys {

std::vector<int> associateMarkers(const std::vector<Eigen::Vector3d>& expected,
                                  const std::vector<Eigen::Vector3d>& measured, double gate,
                                  int dimension) {
  std::vector<std::tuple<double, int, int>> candidates;  // distance, expected, measured
  for (std::size_t i = 0; i < expected.size(); ++i)
    for (std::size_t j = 0; j < measured.size(); ++j) {
      const double distance = (expected[i] - measured[j]).head(dimension).norm();
      if (distance < gate)  // NaN never passes
        candidates.emplace_back(distance, static_cast<int>(i), static_cast<int>(j));
    }
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> match(expected.size(), -1);
  std::vector<bool> used(measured.size(), false);
  for (const auto& [distance, i, j] : candidates) {
    if (match[i] >= 0 || used[j]) continue;
    match[i] = j;
    used[j] = true;
  }
  return match;
}

}  // namespace softafford::qualisys
