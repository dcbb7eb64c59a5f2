#include "softafford/line_search.hpp"

namespace softafford {

LineSearchResult backtrackingLineSearch(double f0, double slope, const LineSearchObjective& f,
                                        const LineSearchFallback& fallback,
                                        const LineSearchOptions& options) {
  LineSearchResult result;
  double alpha = 1.0;
  for (int trial = 0; trial < options.max_trials; ++trial, alpha *= options.shrink) {
    result.step = alpha;
    result.trials = trial + 1;
    const std::optional<double> value = f(alpha);
    if (!value) continue;
    result.value = *value;
    if (*value <= f0 + options.sufficient_decrease * alpha * slope ||
        (fallback && fallback(alpha, *value))) {
      result.accepted = true;
      return result;
    }
  }
  return result;
}

}  // namespace softafford
