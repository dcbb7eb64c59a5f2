// `softafford affordance`: ranks every combination of the pipeline's candidate contacts.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "combination_query.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "manipulability_sets_output.hpp"
#include "pipeline.hpp"
#include "run_logger.hpp"
#include "run_outputs.hpp"

namespace softafford::cli {
namespace {

constexpr const char* kAffordanceHelp =
    "usage: softafford affordance CONFIG [options]\n"
    "  --out DIR            output directory (default: a fresh runs/<name>-affordance-<time>)\n"
    "  --set KEY=VALUE      override a value (as for `run`)\n"
    "  --show-sets N1,N2    also write the manipulability sets of this combination of\n"
    "                       candidate nodes (repeatable; the best's are always written)\n"
    "  --plugin-path DIR    search DIR for plugins first (repeatable)\n"
    "Scores every combination of affordance.contacts_per_combination candidates\n"
    "(affordance.candidates) at least affordance.min_distance apart with the pipeline's\n"
    "affordance metric, at the model's rest state and the markers' rest positions.\n"
    "Writes DIR/ranking.csv (rank, contacts, affordance, area_metric, per_contact) and\n"
    "DIR/summary.json (best combination, numbers scored, times) and, when the metric has\n"
    "them (minkowski), DIR/manipulability_sets.json: the best's and the --show-sets\n"
    "combinations' sets J_ij G_j and their Minkowski sums per marker (`softafford plot DIR`\n"
    "draws them, paper Fig. 7). Exit status 0, 2 on a configuration error, 3 on a runtime\n"
    "fault.\n";

/// "55,98" -> {55, 98}: distinct candidate nodes of the plan.
NodeList requestedNodes(const std::string& text, const core::AffordancePlan& plan) {
  NodeList nodes;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    std::size_t used = 0;
    int node = -1;
    try {
      node = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size())
      throw UsageError("--show-sets expects candidate nodes separated by commas, got '" + text +
                       "'");
    if (core::candidateIndex(plan, node) < 0)
      throw UsageError("--show-sets: node " + std::to_string(node) + " is no affordance candidate");
    if (std::find(nodes.begin(), nodes.end(), node) != nodes.end())
      throw UsageError("--show-sets: node " + std::to_string(node) + " listed twice");
    nodes.push_back(node);
    start = comma + 1;
  }
  return nodes;
}

}  // namespace

int commandAffordance(int argc, char** argv) {
  return guarded(kAffordanceHelp, [&] {
    const Arguments args = parseArguments(
        argc, argv, 2, {"--out", "--set", "--show-sets", "--plugin-path", "--verbose"});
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
    std::vector<core::SetsRequest> requests;
    for (const std::string& text : args.show_sets)
      requests.push_back({requestedNodes(text, *p.affordance_plan), "requested"});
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
    if (!ranking.ranked.empty())
      requests.insert(requests.begin(), {ranking.ranked.front().nodes, "best"});
    const bool sets = !requests.empty() &&
                      core::writeManipulabilitySets(p, *p.affordance_plan, ranking, requests, dir);
    std::printf("\n  outputs: %s%s\n", dir.c_str(),
                sets ? " (ranking.csv, summary.json, manipulability_sets.json)"
                     : " (ranking.csv, summary.json; the metric has no manipulability sets)");
    return 0;
  });
}

}  // namespace softafford::cli
