// `softafford compare`: a table of runs and, for two groups of runs, Welch's t-test of their
// figures (mean tracking error first).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "run_record.hpp"
#include "welch_test.hpp"

namespace softafford::core {

/// A per-run figure the groups are compared on.
struct ComparedFigure {
  std::string name;  ///< the JSON key: tracking_error_mean, final_loss, max_strain, steps,
                     ///< control_ms_mean
  std::optional<double> (*get)(const RunRecord&);
};
/// The figures compared, in order: tracking_error_mean (the paper's feature tracking error,
/// Fig. 14b), final_loss, max_strain, steps, control_ms_mean.
const std::vector<ComparedFigure>& comparedFigures();

/// Welch's test of one figure between the groups; `result` is empty when a run lacks the
/// figure (`missing_in` names the first such run directory).
struct FigureComparison {
  std::string figure;
  std::optional<WelchResult> result;
  std::string missing_in;
};

struct RunComparison {
  std::vector<RunRecord> runs;            ///< group A first, then group B
  int group_a_size = 0;                   ///< runs[0, group_a_size) are group A
  bool grouped = false;                   ///< two groups were given (--vs)
  std::vector<FigureComparison> figures;  ///< only when grouped
};

/// Reads every run directory (readRunRecord). With `group_b` non-empty the runs form two
/// groups, each needing at least 2 runs (else ConfigError), and every compared figure is
/// tested.
RunComparison compareRuns(const std::vector<std::string>& group_a,
                          const std::vector<std::string>& group_b);

/// The human-readable table (and the groups' tests).
std::string comparisonText(const RunComparison& comparison);
/// The same as one JSON document (fields: README "softafford compare").
std::string comparisonJson(const RunComparison& comparison);

}  // namespace softafford::core
