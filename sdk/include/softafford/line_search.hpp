// Backtracking (Armijo) line search, shared by the models' Newton solvers.
//
// Along a descent direction p from x, with f0 = f(x) and slope = grad f(x) . p < 0, the trial
// steps alpha = 1, shrink, shrink^2, ... are tried until one satisfies the sufficient-decrease
// (Armijo) condition  f(x + alpha p) <= f0 + c * alpha * slope, or one is accepted by the
// caller's fallback (e.g. where the change of f is below its round-off), or the trials run out.
#pragma once

#include <functional>
#include <optional>

namespace softafford {

struct LineSearchOptions {
  double sufficient_decrease = 1e-4;  ///< Armijo's c, in (0, 1)
  double shrink = 0.5;                ///< factor between trial steps, in (0, 1)
  int max_trials = 40;                ///< trial steps before giving up
};

struct LineSearchResult {
  bool accepted = false;
  double step = 0.0;   ///< alpha of the accepted trial (of the last one tried if none)
  double value = 0.0;  ///< f at the accepted trial (at the last admissible one if none)
  int trials = 0;      ///< trial steps evaluated
};

/// Objective along the direction: f(x + alpha p), or std::nullopt where x + alpha p is
/// inadmissible (e.g. an inverted element); such a trial is neither accepted nor passed to
/// the fallback. The last call belongs to the accepted step, so the callback may keep the
/// trial state it built.
using LineSearchObjective = std::function<std::optional<double>(double alpha)>;
/// Called for an admissible trial that fails the Armijo condition, with alpha and f there;
/// true accepts the step anyway.
using LineSearchFallback = std::function<bool(double alpha, double value)>;

/// Backtracks from alpha = 1 (see the top of this file). `slope` should be negative; with a
/// non-negative slope no trial can satisfy the Armijo condition (only the fallback accepts).
LineSearchResult backtrackingLineSearch(double f0, double slope, const LineSearchObjective& f,
                                        const LineSearchFallback& fallback = {},
                                        const LineSearchOptions& options = {});

}  // namespace softafford
