// `softafford affordance`: ranks every combination of the pipeline's candidate contacts.
#include <cstdio>
#include <filesystem>

#include "command_support.hpp"
#include "commands.hpp"
#include "pipeline.hpp"
#include "run_logger.hpp"
#include "run_outputs.hpp"

namespace softafford::cli {
namespace {

constexpr const char* kAffordanceHelp =
    "usage: softafford affordance CONFIG [options]\n"
    "  --out DIR            output directory (default: a fresh runs/<name>-affordance-<time>)\n"
    "  --set KEY=VALUE      override a value (as for `run`)\n"
    "  --plugin-path DIR    search DIR for plugins first (repeatable)\n"
    "Scores every combination of affordance.contacts_per_combination candidates\n"
    "(affordance.candidates) at least affordance.min_distance apart with the pipeline's\n"
    "affordance metric, at the model's rest state and the markers' rest positions.\n"
    "Writes DIR/ranking.csv (rank, contacts, affordance, area_metric, per_contact) and\n"
    "DIR/summary.json (best combination, numbers scored, times). Exit status 0, 2 on a\n"
    "configuration error, 3 on a runtime fault.\n";

}  // namespace

int commandAffordance(int argc, char** argv) {
  return guarded(kAffordanceHelp, [&] {
    const Arguments args =
        parseArguments(argc, argv, 2, {"--out", "--set", "--plugin-path", "--verbose"});
    if (args.help) return std::fputs(kAffordanceHelp, stdout), 0;
    if (args.positional.size() != 1)
      throw UsageError(args.positional.empty() ? "missing CONFIG" : "expected one CONFIG");
    core::RunLogger logger(args.verbose);
    core::PluginRegistry registry(core::PluginRegistry::defaultSearchPath(args.plugin_paths),
                                  logger);
    core::PipelineConfig config =
        core::loadPipelineConfig(args.positional[0], args.overrides, registry);
    auto pipeline = core::buildPipeline(std::move(config), registry);
    core::Pipeline& p = *pipeline;
    if (!p.affordance_plan)
      throw p.config.root.error(
          "`softafford affordance` needs an `affordance:` section with `candidates`", "pipeline");
    const core::AffordanceRanking ranking =
        p.contact_choice ? *p.contact_choice : core::rankCombinations(p, *p.affordance_plan);
    const std::string dir =
        args.out_dir ? *args.out_dir : core::freshRunDirectory(p.name + "-affordance");
    std::filesystem::create_directories(dir);
    core::writeRanking(p, *p.affordance_plan, ranking, dir);
    std::printf("%s: %zu combinations scored (%lld closer than %g m skipped) in %.1f ms",
                p.name.c_str(), ranking.ranked.size(), ranking.filtered_out,
                p.affordance_plan->min_distance, ranking.jacobian_ms + ranking.scoring_ms);
    if (!ranking.ranked.empty()) {
      std::printf("; best:");
      for (int node : ranking.ranked.front().nodes) std::printf(" %d", node);
      std::printf(" (%.6g %s)", ranking.ranked.front().score.score, ranking.unit.c_str());
    }
    std::printf("\n  outputs: %s\n", dir.c_str());
    return 0;
  });
}

}  // namespace softafford::cli
