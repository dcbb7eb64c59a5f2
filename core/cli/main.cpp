// softafford: run, validate and inspect soft-tissue manipulation pipelines.
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.hpp"
#include "run_outputs.hpp"

namespace {

constexpr const char* kUsage =
    "usage: softafford <command> [options]\n"
    "\n"
    "commands:\n"
    "  run CONFIG [--out DIR] [--set KEY=VALUE]... [--plugin-path DIR]... [--realtime]\n"
    "                      run a pipeline; writes config.resolved.yaml, log.csv, summary.json\n"
    "  validate CONFIG     check a pipeline (everything run checks) without running it\n"
    "  plugins [NAME]      list loadable plugins (--json), or one plugin's parameters\n"
    "  check-model CONFIG  check the model's Jacobians against finite differences\n"
    "  compare RUN_DIR... [--vs RUN_DIR...] [--json]\n"
    "                      table of runs; Welch's t-test between two groups of runs\n"
    "  plot RUN_DIR... [--out DIR]\n"
    "                      PNG figures of loss, strain, tracking error, actions over time\n"
    "  affordance CONFIG [--out DIR]\n"
    "                      rank the combinations of the candidate contacts (affordance:)\n"
    "  sweep CONFIG [--out DIR] [--jobs N]\n"
    "                      run every ranked combination; affordance vs strain (Spearman)\n"
    "  --version           print the version\n"
    "\n"
    "Each command takes --help. Exit status: 0 task achieved, 1 task not achieved,\n"
    "2 configuration error, 3 runtime fault, 130/143 run interrupted by SIGINT/SIGTERM.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--version" || command == "version") {
    std::printf("softafford %s\n", softafford::core::versionString().c_str());
    return 0;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (command == "run") return softafford::cli::commandRun(argc, argv);
  if (command == "validate") return softafford::cli::commandValidate(argc, argv);
  if (command == "plugins") return softafford::cli::commandPlugins(argc, argv);
  if (command == "check-model") return softafford::cli::commandCheckModel(argc, argv);
  if (command == "compare") return softafford::cli::commandCompare(argc, argv);
  if (command == "plot") return softafford::cli::commandPlot(argc, argv);
  if (command == "affordance") return softafford::cli::commandAffordance(argc, argv);
  if (command == "sweep") return softafford::cli::commandSweep(argc, argv);
  std::fprintf(stderr, "softafford: unknown command '%s'\n\n%s", command.c_str(), kUsage);
  return 2;
}
