// `softafford check-model CONFIG [--out DIR] [--against PLUGIN]`: the model section of a
// pipeline, with its contacts, checked against finite differences (and another model).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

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
    "Builds the pipeline's `model:` with its `contacts:` twice: as configured (the model under\n"
    "test) and as a reference whose forward solves converge far below the finite-difference\n"
    "step (the model's convergeForwardSolves). The Jacobians (step, static) and VJPs of the\n"
    "model under test, at the reference's converged state, are compared with central finite\n"
    "differences of the reference's converged maps and with J^T g. DIR/check.json: verdict,\n"
    "jacobian_fd_max_rel_error, vjp_rel_error and their bounds (scaled with the tolerance of\n"
    "the Jacobian solves), reference (solver, tolerance), fd_step, pipeline_vs_converged (how\n"
    "far the pipeline's own forward solve is from the converged map, when it did not\n"
    "converge, e.g. a fixed iteration budget), solver_iterations, timing_ms, nodes, elements.\n"
    "--against fem: the same mesh, material and boundary in another model plugin, both\n"
    "driven to equilibrium by the same displacement of the contacts (default [0.025, 0, 0] m);\n"
    "per-node NMSE in DIR/nmse.csv, nmse_mean/nmse_max in check.json (normalised by the mean\n"
    "squared reference displacement over the non-fixed nodes).\n"
    "With `contacts: auto` the contacts checked are those the affordance ranking picks (as\n"
    "`run` does; printed). A pipeline without a `model:` (e.g. a model-free controller) gets\n"
    "its world's model checked (world.model, contacts resolved to its nearest nodes; printed).\n"
    "Prints the verdict and its figures; the whole report is DIR/check.json (with\n"
    "model_section and contact_nodes: what was checked).\n"
    "Exit status 0 when every check passed its bound, 1 otherwise (FAILED: a derivative is\n"
    "wrong; inconclusive: the reference did not converge), 2 config error.\n";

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

void printMode(const char* name, const core::ModeCheckResult& m) {
  if (!m.ran) {
    std::printf("  %-6s not run: %s\n", name, m.error.c_str());
    return;
  }
  std::printf("  %-6s J vs FD %.3g (bound %.3g), VJP %.3g (bound %.3g)%s\n", name,
              m.jacobian_fd_max_rel_error, m.jacobian_bound, m.vjp_rel_error, m.vjp_bound,
              m.reference_converged ? "" : "; the reference did not converge");
  if (m.pipeline.computed)
    std::printf(
        "         the pipeline's own solve (%s, %d iterations%s) is %.3g m from the converged "
        "map; its derivative differs by %.3g\n",
        m.forward.method.c_str(), m.forward.iterations,
        m.forward.fixed_budget ? ", fixed budget" : ", not converged", m.pipeline.max_node_gap_m,
        m.pipeline.map_derivative_gap);
}

std::string nodeListText(const NodeList& nodes) {
  std::string text = "[";
  for (std::size_t k = 0; k < nodes.size(); ++k)
    text += (k > 0 ? ", " : "") + std::to_string(nodes[k]);
  return text + "]";
}

/// The model section check-model checks, and how its contacts are found.
struct ModelUnderCheck {
  const Value* section = nullptr;
  std::string source;  ///< "model" or "world.model"
  /// The contacts chosen at build time (`contacts: auto`), or the world's contact points
  /// (d*l, m) for the world's model; both empty: the pipeline's `contacts:` as written.
  std::optional<NodeList> chosen_nodes;
  Vector contact_points;
};

/// The pipeline's `model:` (with `contacts: auto`, built as `run` builds it so that the
/// ranking picks the contacts), or without one the world's `model:`. Throws ConfigError.
ModelUnderCheck modelUnderCheck(const core::PipelineConfig& config,
                                core::PluginRegistry& registry) {
  const Value& root = config.root;
  ModelUnderCheck m;
  const Value* world = root.find("world");
  if (root.has("model")) {
    m.section = &root.at("model");
    m.source = "model";
    if (!core::isAutoContacts(root)) return m;
  } else if (world && world->has("model")) {
    m.section = &world->at("model");
    m.source = "world.model";
  } else {
    throw root.error(
        "check-model needs a `model:` section, or a `world:` with a `model:` to check instead",
        "pipeline");
  }
  const auto pipeline = core::buildPipeline(config, registry);
  if (root.has("model")) {
    m.chosen_nodes = pipeline->contact_nodes;
  } else {
    m.contact_points = pipeline->contact_rest;
  }
  return m;
}

/// The contacts of the model under check, with a line saying where they came from.
NodeList contactNodes(const ModelUnderCheck& m, const DeformationModel& model, const Value& root) {
  if (m.chosen_nodes) {
    std::printf("check-model: contacts: auto -> %s (the affordance ranking's best combination)\n",
                nodeListText(*m.chosen_nodes).c_str());
    return *m.chosen_nodes;
  }
  if (m.contact_points.size() == 0) return core::resolveContactNodes(model, root.at("contacts"));
  const int d = model.dimension();
  std::vector<Value> points;
  for (int k = 0; k < m.contact_points.size() / d; ++k)
    points.push_back(Value::map(
        {{"position", Value::reals(std::vector<double>(m.contact_points.data() + d * k,
                                                       m.contact_points.data() + d * (k + 1)))}},
        root.at("contacts").location()));
  const NodeList nodes = core::resolveContactNodes(
      model, Value::list(std::move(points), root.at("contacts").location()));
  std::printf(
      "check-model: the pipeline has no `model:`: checking the world's (world.model), "
      "contacts at its nodes %s\n",
      nodeListText(nodes).c_str());
  return nodes;
}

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
    registry.context().dt = root.getReal("dt");
    registry.context().dt_entry = root.at("dt");
    registry.context().seed = static_cast<std::uint64_t>(root.getInt("seed"));
    registry.context().config_dir = config.base_dir;
    const ModelUnderCheck under_check = modelUnderCheck(config, registry);
    const Value& section = *under_check.section;
    auto model = registry.create<DeformationModel>(section, PluginKind::DeformationModel);
    const NodeList contact_nodes = contactNodes(under_check, *model, root);
    model->setContacts(contact_nodes);
    // The reference: a second instance from the same section (checkModel converges it).
    auto reference = registry.create<DeformationModel>(section, PluginKind::DeformationModel);

    core::CheckModelOptions options;
    options.seed = registry.context().seed;
    const core::CheckModelReport report = core::checkModel(*model, *reference, options);
    const std::string dir =
        args.out_dir ? *args.out_dir : core::freshRunDirectory(root.getString("name") + "-check");
    std::filesystem::create_directories(dir);
    // Which section was checked, at which model nodes (contacts: auto, the world's model).
    core::JsonWriter checked;
    checked.beginObject().field("model_section", under_check.source).key("contact_nodes");
    checked.beginArray();
    for (int node : contact_nodes) checked.value(node);
    checked.endArray().endObject();
    std::string json = mergeJsonObjects(core::checkModelJson(report), checked.str());
    bool against_converged = true;
    if (args.against) {
      core::JsonWriter extra;
      extra.beginObject();
      against_converged =
          compareAgainst(registry, section, *model, *args.against, args.displacement, dir, extra);
      extra.endObject();
      json = mergeJsonObjects(json, extra.str());
    }
    std::ofstream(std::filesystem::path(dir) / "check.json") << json << "\n";
    const bool passed = report.passed();
    std::printf("check-model: reference %s\n",
                report.reference_solver.empty() ? "the model as configured (no converging solver)"
                                                : report.reference_solver.c_str());
    printMode("step", report.step);
    printMode("static", report.statics);
    std::printf("  model  %d nodes, %d elements, %s\n", report.nodes, report.elements,
                under_check.source.c_str());
    std::printf("check-model: %s (outputs in %s)\n", report.verdict().c_str(), dir.c_str());
    if (!against_converged)
      std::printf("check-model: a solve of the comparison did not converge\n");
    return passed && against_converged ? 0 : 1;
  });
}

}  // namespace softafford::cli
