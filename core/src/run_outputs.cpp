#include "run_outputs.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>

#include "json_writer.hpp"
#include "yaml_value.hpp"

namespace fs = std::filesystem;

namespace softafford::core {
namespace {

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw RuntimeFault("cannot write " + path.string());
}

void writeVector(JsonWriter& json, const Vector& v) {
  json.beginArray();
  for (Index i = 0; i < v.size(); ++i) json.value(v[i]);
  json.endArray();
}

}  // namespace

std::string versionString() {
  return std::string(SOFTAFFORD_PROJECT_VERSION) + " (" + SOFTAFFORD_GIT_COMMIT + ")";
}

std::string freshRunDirectory(const std::string& name) {
  std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::gmtime(&now));
  std::string safe;
  for (char c : name)
    safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  fs::path base = fs::path("runs") / (safe + "-" + stamp);
  fs::path dir = base;
  for (int n = 2; fs::exists(dir); ++n) dir = base.string() + "-" + std::to_string(n);
  return dir.string();
}

void writeResolvedConfig(const PipelineConfig& config, const std::string& dir) {
  std::string header =
      "# resolved from " + config.file + " by softafford " + versionString() + "\n";
  // A choice section is written as its chosen alternative, in place: this file is a plain
  // pipeline that runs the same; which alternative it was is said here.
  for (const ChoiceMade& choice : config.choices) {
    std::string labels;
    for (const auto& label : choice.labels) labels += (labels.empty() ? "" : ", ") + label;
    header +=
        "# " + choice.path + ": use: " + choice.label + " (of the alternatives " + labels + ")\n";
  }
  writeFile(fs::path(dir) / "config.resolved.yaml", header + toYaml(config.root));
}

std::string summaryJson(const Pipeline& p, const RunResult& r) {
  JsonWriter json;
  json.beginObject();
  json.field("name", p.name);
  json.key("version").beginObject();
  json.field("project", SOFTAFFORD_PROJECT_VERSION).field("commit", SOFTAFFORD_GIT_COMMIT);
  json.endObject();
  json.key("plugins").beginObject();
  for (const auto& [section, plugin] : p.plugins) json.field(section, plugin);
  json.endObject();
  json.key("choices").beginObject();  // choice sections: slot -> the chosen label
  for (const ChoiceMade& choice : p.config.choices) json.field(choice.path, choice.label);
  json.endObject();
  if (!p.contact_nodes.empty()) {  // model nodes; with `contacts: auto` the ranking's best
    json.key("contacts").beginArray();
    for (int node : p.contact_nodes) json.value(node);
    json.endArray();
  }
  json.field("converged", r.converged);
  json.field("stop_reason", r.stop_reason);
  json.field("steps", r.steps);
  json.field("initial_loss", r.initial_loss);
  json.field("final_loss", r.final_loss);
  json.key("final_kappa");
  writeVector(json, r.final_kappa);
  json.key("target_kappa");
  writeVector(json, r.target_kappa);
  json.field("marker_rmse_m", r.marker_rmse_m);
  if (r.true_final_kappa) {  // a simulated world's true markers, without sensor noise
    json.key("true_final_kappa");
    writeVector(json, *r.true_final_kappa);
    json.field("true_marker_rmse_m", r.true_marker_rmse_m);
  }
  json.field("max_strain", r.max_strain);
  json.field("strain_measure", p.limits.strain ? strainMeasureName(p.limits.strain->measure)
                                               : strainMeasureName(StrainMeasure::AreaRatio));
  json.field("final_total_strain", r.final_total_strain);
  json.field("tracking_error_mean", r.tracking_error.mean());
  json.field("tracking_error_steps", r.tracking_error.count);
  json.key("controller_metrics").beginObject();
  for (const auto& [name, stats] : r.controller_metrics) {
    json.key(name).beginObject();
    json.field("mean", stats.mean());
    json.field("max", stats.count > 0 ? std::optional<double>(stats.max) : std::nullopt);
    json.field("sum", stats.sum);
    json.endObject();
  }
  json.endObject();
  if (r.affordance_score) {
    json.key("affordance").beginObject();
    json.field("score", *r.affordance_score).field("unit", r.affordance_unit);
    json.field("detail", r.affordance_detail);
    json.endObject();
  }
  json.key("timing_ms").beginObject();
  for (const auto& [stage, stats] : r.timing_ms) {
    json.key(stage).beginObject();
    json.field("mean", stats.mean).field("p50", stats.p50).field("p95", stats.p95);
    json.field("max", stats.max);
    json.endObject();
  }
  json.endObject();
  json.field("loop_rate_hz", r.loop_rate_hz);
  json.field("deadline_overruns", r.deadline_overruns);
  json.field("clamped_actions", r.clamped_actions);
  json.field("unconverged_model_steps", r.unconverged_model_steps);
  json.field("unconverged_world_steps", r.unconverged_world_steps);
  json.field("model_steps_at_fixed_budget", r.model_steps_at_fixed_budget);
  json.field("exit_status", r.exitStatus());
  json.endObject();
  return json.str() + "\n";
}

void writeSummary(const Pipeline& pipeline, const RunResult& result, const std::string& dir) {
  writeFile(fs::path(dir) / "summary.json", summaryJson(pipeline, result));
}

}  // namespace softafford::core
