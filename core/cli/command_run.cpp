// `softafford run` and `softafford validate`.
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "command_support.hpp"
#include "commands.hpp"
#include "pipeline.hpp"
#include "run_logger.hpp"
#include "run_loop.hpp"
#include "run_outputs.hpp"

namespace softafford::cli {
namespace {

constexpr const char* kRunHelp =
    "usage: softafford run CONFIG [options]\n"
    "  --out DIR            output directory (default: a fresh runs/<name>-<time>)\n"
    "  --set KEY=VALUE      override a value; KEY is a dotted path (features[0].target_factor),\n"
    "                       VALUE is YAML: --set contacts=[77,118]; on a controller with\n"
    "                       alternatives (docs/pipeline-choices.md) --set controller.use=adaptive\n"
    "                       swaps it; --set limits.strain_limit=null drops the strain limit\n"
    "  --plugin-path DIR    search DIR for plugins first (repeatable)\n"
    "  --realtime           pace the loop by the wall clock and count deadline overruns\n"
    "  --verbose            print informational messages too\n"
    "Writes DIR/config.resolved.yaml, DIR/log.csv, DIR/summary.json, DIR/run.log.\n"
    "Exit status: 0 task achieved, 1 not achieved, 2 configuration error, 3 runtime fault,\n"
    "130 (SIGINT) or 143 (SIGTERM) interrupted: the actuators are stopped at once, the run\n"
    "ends at its solvers' next iteration with stop_reason \"interrupted\" and writes its\n"
    "outputs; a second signal ends the process without them.\n";

constexpr const char* kValidateHelp =
    "usage: softafford validate CONFIG [--set KEY=VALUE]... [--plugin-path DIR]...\n"
    "Checks everything `run` checks before its first step (YAML, every key and value, every\n"
    "plugin built and wired, contacts, markers, vector lengths against the dimension, the stop\n"
    "criteria against the feature components, the controller's reset) without running: a\n"
    "pipeline that validates never fails `run` with a configuration error.\n"
    "Exit status 0 if valid, 2 otherwise.\n";

void onSignal(int signal) {
  core::requestStop(signal);
  std::signal(signal, SIG_DFL);  // a second one ends the process (async-signal-safe)
}

const std::string& configArgument(const Arguments& args) {
  if (args.positional.size() != 1)
    throw UsageError(args.positional.empty() ? "missing CONFIG" : "expected one CONFIG");
  return args.positional[0];
}

/// Everything `run` and `validate` check: the file, overrides, every plugin built and wired.
std::unique_ptr<core::Pipeline> loadPipeline(const Arguments& args,
                                             core::PluginRegistry& registry) {
  core::PipelineConfig config =
      core::loadPipelineConfig(configArgument(args), args.overrides, registry);
  return core::buildPipeline(std::move(config), registry);
}

std::vector<std::string> searchPath(const Arguments& args) {
  return core::PluginRegistry::defaultSearchPath(args.plugin_paths);
}

}  // namespace

int commandRun(int argc, char** argv) {
  return guarded(kRunHelp, [&] {
    const Arguments args = parseArguments(
        argc, argv, 2, {"--out", "--set", "--plugin-path", "--realtime", "--verbose"});
    if (args.help) return std::fputs(kRunHelp, stdout), 0;
    core::RunLogger logger(args.verbose);
    core::PluginRegistry registry(searchPath(args), logger);
    auto pipeline = loadPipeline(args, registry);

    core::RunOptions options;
    options.out_dir = args.out_dir ? *args.out_dir : core::freshRunDirectory(pipeline->name);
    options.realtime = args.realtime;
    std::filesystem::create_directories(options.out_dir);
    logger.attachFile((std::filesystem::path(options.out_dir) / "run.log").string());
    core::writeResolvedConfig(pipeline->config, options.out_dir);

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const core::RunResult result = core::runPipeline(*pipeline, options, logger);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    core::writeSummary(*pipeline, result, options.out_dir);

    std::printf("%s: %s after %d steps (%s), final loss %.6g", pipeline->name.c_str(),
                result.converged ? "task achieved" : "task not achieved", result.steps,
                result.stop_reason.c_str(), result.final_loss);
    if (result.marker_rmse_m) std::printf(", marker RMSE %.3g m", *result.marker_rmse_m);
    if (result.max_strain) std::printf(", max strain %.4f", *result.max_strain);
    std::printf("\n  outputs: %s\n", options.out_dir.c_str());
    return result.exitStatus();
  });
}

int commandValidate(int argc, char** argv) {
  return guarded(kValidateHelp, [&] {
    const Arguments args = parseArguments(argc, argv, 2, {"--set", "--plugin-path", "--verbose"});
    if (args.help) return std::fputs(kValidateHelp, stdout), 0;
    core::RunLogger logger(args.verbose);
    core::PluginRegistry registry(searchPath(args), logger);
    auto pipeline = loadPipeline(args, registry);
    const std::string& file = configArgument(args);
    std::printf("%s: valid (%d contacts, %d markers, %d feature components, dimension %d)\n",
                file.c_str(), pipeline->contactCount(), pipeline->markerCount(),
                pipeline->features.size(), pipeline->dimension);
    return 0;
  });
}

}  // namespace softafford::cli
