// `softafford check-model CONFIG [--out DIR] [--against PLUGIN]`: the model section of a
// pipeline, with its contacts, checked against finite differences (and another model).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "check_model.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "model_against.hpp"
#include "pipeline.hpp"
#include "run_logger.hpp"
#include "run_outputs.hpp"

namespace softafford::cli {
namespace {

constexpr const char* kHelp =
    "usage: softafford check-model CONFIG [--out DIR] [--against PLUGIN [--displacement X,Y[,Z]]]\n"
    "                               [--set KEY=VALUE]... [--plugin-path DIR]...\n"
    "Builds the pipeline's `model:` with its `contacts:` and writes DIR/check.json:\n"
    "jacobian_fd_max_rel_error (step and static Jacobians vs central finite differences of\n"
    "the converged maps), vjp_rel_error, solver_iterations, timing_ms, nodes, elements.\n"
    "--against fem: the same mesh, material and boundary in another model plugin, both\n"
    "driven to equilibrium by the same displacement of the contacts (default [0.025, 0, 0] m);\n"
    "per-node NMSE in DIR/nmse.csv, nmse_mean/nmse_max in check.json (normalised by the mean\n"
    "squared reference displacement over the non-fixed nodes).\n"
    "Exit status 0 when every check passed its tolerance, 1 otherwise, 2 config error.\n";

/// Adds the members of JSON object `extra` ("{...}") to JSON object `base`.
std::string mergeJsonObjects(const std::string& base, const std::string& extra) {
  const auto base_end = base.rfind('}');
  const auto extra_begin = extra.find('{'), extra_end = extra.rfind('}');
  const std::string members = extra.substr(extra_begin + 1, extra_end - extra_begin - 1);
  if (members.find_first_not_of(" \n") == std::string::npos) return base;
  std::string head = base.substr(0, base_end);
  while (!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
  return head + "," + members + "}";
}

/// Tolerances of the pass/fail verdict (the issue's: 1e-5 for J, 1e-8 for the VJP).
constexpr double kJacobianTolerance = 1e-5;
constexpr double kVjpTolerance = 1e-8;

}  // namespace

int commandCheckModel(int argc, char** argv) {
  return guarded(kHelp, [&]() -> int {
    const Arguments args = parseArguments(
        argc, argv, 2,
        {"--out", "--set", "--plugin-path", "--verbose", "--against", "--displacement"});
    if (args.help) return std::fputs(kHelp, stdout), 0;
    if (args.positional.size() != 1) throw UsageError("expected one CONFIG");
    core::RunLogger logger(args.verbose);
    core::PluginRegistry registry(core::PluginRegistry::defaultSearchPath(args.plugin_paths),
                                  logger);
    core::PipelineConfig config =
        core::loadPipelineConfig(args.positional[0], args.overrides, registry);
    const Value& root = config.root;
    if (!root.has("model")) throw root.error("check-model needs a `model:` section", "pipeline");
    registry.context().dt = root.getReal("dt");
    registry.context().seed = static_cast<std::uint64_t>(root.getInt("seed"));
    registry.context().config_dir = config.base_dir;
    auto model = registry.create<DeformationModel>(root.at("model"), PluginKind::DeformationModel);
    model->setContacts(core::resolveContactNodes(*model, root.at("contacts")));

    core::CheckModelOptions options;
    options.seed = registry.context().seed;
    const core::CheckModelReport report = core::checkModel(*model, options);
    const std::string dir =
        args.out_dir ? *args.out_dir : core::freshRunDirectory(root.getString("name") + "-check");
    std::filesystem::create_directories(dir);
    std::string json = core::checkModelJson(report);
    bool against_converged = true;
    if (args.against) {
      core::JsonWriter extra;
      extra.beginObject();
      against_converged = compareAgainst(registry, root.at("model"), *model, *args.against,
                                         args.displacement, dir, extra);
      extra.endObject();
      json = mergeJsonObjects(json, extra.str());
    }
    std::ofstream(std::filesystem::path(dir) / "check.json") << json << "\n";
    std::printf("%s\n", json.c_str());
    const bool passed = report.step.ran && report.statics.ran &&
                        report.step.jacobian_fd_max_rel_error <= kJacobianTolerance &&
                        report.statics.jacobian_fd_max_rel_error <= kJacobianTolerance &&
                        report.step.vjp_rel_error <= kVjpTolerance &&
                        report.statics.vjp_rel_error <= kVjpTolerance;
    const bool forward_converged =
        report.step.forward_converged_in_fd && report.statics.forward_converged_in_fd;
    if (!forward_converged) {
      std::printf(
          "check-model: a forward solve did not converge during finite differences, so the\n"
          "  FD reference is not the converged map that jacobian() differentiates; rerun with\n"
          "  a converging solver, e.g. --set 'model.step={solver: newton, tolerance: 1.0e-12}'\n");
    }
    std::printf("check-model: %s (outputs in %s)\n",
                passed && forward_converged ? "passed" : "FAILED", dir.c_str());
    if (!against_converged)
      std::printf("check-model: a solve of the comparison did not converge\n");
    return passed && forward_converged && against_converged ? 0 : 1;
  });
}

}  // namespace softafford::cli
