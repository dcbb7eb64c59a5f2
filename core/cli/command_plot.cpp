// `softafford plot RUN_DIR... [--out DIR]`: PNG figures of runs over time, overlaid.
#include <cstdio>
#include <filesystem>

#include "command_support.hpp"
#include "commands.hpp"
#include "run_plot.hpp"

namespace softafford::cli {
namespace {

constexpr const char* kHelp =
    "usage: softafford plot RUN_DIR... [--out DIR]\n"
    "Draws the runs' log.csv over time t (s), every run overlaid and labelled by its directory\n"
    "and controller, into DIR (default: the first RUN_DIR's plots/):\n"
    "  loss.png            the loss (log scale)\n"
    "  max_strain.png      the largest element strain per step (the world's true strain in\n"
    "                      simulation) and, dashed, each run's limits.strain_limit max\n"
    "  tracking_error.png  |kappa measured at k+1 - kappa predicted at k| per step (only when a\n"
    "                      log has the tracking_error column)\n"
    "  actions.png         |a_c| per contact c and step (mm)\n"
    "  overview.png        the four panels in one figure (as the paper's Fig. 8)\n"
    "A `softafford sweep` directory (with sweep.csv) draws sweep.png instead: affordance\n"
    "against final total strain, the fit strain = a / affordance + b, rho, p (Fig. 12).\n"
    "A directory with manipulability_sets.json (`softafford affordance`'s, or a sweep's)\n"
    "draws manipulability_sets.png: per combination and marker, the single-contact sets\n"
    "J_ij G_j, their Minkowski sum and the marker's loss-decrease direction (Fig. 7; 2D).\n"
    "Runs Debian's /usr/bin/python3 with matplotlib (Agg backend; package python3-matplotlib,\n"
    "scripts/install-deps), or the interpreter named by $SOFTAFFORD_PYTHON.\n"
    "Exit status 0; 2 for a missing run directory, summary.json or log.csv, or a missing\n"
    "interpreter or matplotlib; 3 if drawing fails.\n";

}  // namespace

int commandPlot(int argc, char** argv) {
  return guarded(kHelp, [&] {
    const Arguments args = parseArguments(argc, argv, 2, {"--out"});
    if (args.help) return std::fputs(kHelp, stdout), 0;
    if (args.positional.empty()) throw UsageError("missing RUN_DIR");
    const std::string out = args.out_dir
                                ? *args.out_dir
                                : (std::filesystem::path(args.positional[0]) / "plots").string();
    return core::plotRuns(args.positional, out);
  });
}

}  // namespace softafford::cli
