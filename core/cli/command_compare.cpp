// `softafford compare RUN_DIR... [--vs RUN_DIR...] [--json]`: a table of runs and Welch's
// t-test between two groups of runs.
#include <cstdio>
#include <cstring>

#include "command_support.hpp"
#include "commands.hpp"
#include "run_comparison.hpp"

namespace softafford::cli {
namespace {

constexpr const char* kHelp =
    "usage: softafford compare RUN_DIR... [--vs RUN_DIR...] [--json]\n"
    "Reads each run directory (the --out DIR of `softafford run`: summary.json, and\n"
    "config.resolved.yaml when present) and prints a row per run: run, controller (summary.json\n"
    "plugins.controller), converged (yes/no and the stop reason), steps, final loss, max strain\n"
    "(the world's true strain in simulation, in summary.json's strain_measure), mean tracking\n"
    "error (tracking_error_mean, '-' when the run has none) and mean control-stage time (ms).\n"
    "  --vs RUN_DIR...  the runs before --vs are group A, those after it group B (at least 2\n"
    "                   each); adds Welch's two-sided t-test of mean(A) = mean(B) for\n"
    "                   tracking_error_mean, final_loss, max_strain, steps and control_ms_mean:\n"
    "                   means, sample standard deviations, t, Welch-Satterthwaite df and p\n"
    "  --json           print one JSON document instead (runs[], and with --vs groups{A,B} and\n"
    "                   welch{FIGURE: {n_a, n_b, mean_a, sd_a, mean_b, sd_b, t, df, p}})\n"
    "Exit status 0; 2 for a missing run directory, a missing or malformed summary.json, or a\n"
    "group with fewer than 2 runs.\n";

}  // namespace

int commandCompare(int argc, char** argv) {
  return guarded(kHelp, [&] {
    int vs = argc;  // index of --vs, argc when absent
    for (int i = 2; i < argc; ++i)
      if (std::strcmp(argv[i], "--vs") == 0) {
        if (vs != argc) throw UsageError("--vs given twice: compare takes two groups");
        vs = i;
      }
    const Arguments a = parseArguments(vs, argv, 2, {"--json"});
    const Arguments b = vs < argc ? parseArguments(argc, argv, vs + 1, {"--json"}) : Arguments{};
    if (a.help || b.help) return std::fputs(kHelp, stdout), 0;
    if (a.positional.empty())
      throw UsageError(vs < argc ? "missing the RUN_DIRs of group A before --vs"
                                 : "missing RUN_DIR");
    if (vs < argc && b.positional.empty())
      throw UsageError("missing the RUN_DIRs of group B after --vs");
    const core::RunComparison comparison = core::compareRuns(a.positional, b.positional);
    const std::string text =
        a.json || b.json ? core::comparisonJson(comparison) : core::comparisonText(comparison);
    std::fputs(text.c_str(), stdout);
    return 0;
  });
}

}  // namespace softafford::cli
