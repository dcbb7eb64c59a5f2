// `softafford plot`: PNG figures of runs over time, drawn by plot_runs.py (matplotlib, Agg
// backend) under Debian's /usr/bin/python3, never whatever `python3` comes first on PATH.
#pragma once

#include <string>
#include <vector>

#include "run_record.hpp"

namespace softafford::core {

/// The interpreter: $SOFTAFFORD_PYTHON when set (documented, for systems whose python3 with
/// matplotlib lives elsewhere), else /usr/bin/python3.
std::string plotInterpreter();
/// plot_runs.py beside the executable: <exe>/../share/softafford/plot_runs.py, both in the
/// build tree (copied there at configure time) and in an installed prefix.
std::string plotScriptPath();

/// The label of a run in the legends: the run directory's last component and its controller,
/// "pre_mpc (mpc)".
std::string plotLabel(const RunRecord& run);

/// Draws the runs (readRunRecord each; each needs DIR/log.csv) into `out_dir` (created):
/// loss.png, max_strain.png (with the strain limit of each run's limits.strain_limit),
/// tracking_error.png (when a log has the column), actions.png (|a_c| per contact) and
/// overview.png (the four panels). Returns the script's exit status: 0 drawn. Throws
/// ConfigError for a missing run directory, summary.json or log.csv, a missing interpreter
/// or script, and when the interpreter has no matplotlib (the script's exit status 2);
/// RuntimeFault when the script fails otherwise.
/// A directory with a sweep.csv is a `softafford sweep`'s: sweep directories (not mixed with
/// runs) are drawn into out_dir/sweep.png instead, affordance against final total strain
/// with the reciprocal fit (paper Fig. 12). A directory with a manipulability_sets.json (a
/// `softafford affordance` one, which has ranking.csv and needs the file, or a sweep's) is
/// also drawn into out_dir/manipulability_sets.png (paper Fig. 7; 2D only).
int plotRuns(const std::vector<std::string>& run_dirs, const std::string& out_dir);

}  // namespace softafford::core
