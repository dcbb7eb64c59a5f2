#include "run_record.hpp"

#include <filesystem>

#include "config_anchor.hpp"
#include "softafford/value.hpp"
#include "yaml_value.hpp"

namespace fs = std::filesystem;

namespace softafford::core {
namespace {

/// A number, or empty for null / absent; any other type is an error at the value.
std::optional<double> optionalNumber(const Value& map, const std::string& key) {
  const Value* v = map.find(key);
  if (!v || v->isNull()) return std::nullopt;
  if (!v->isNumber()) throw v->error("expected a number or null, got " + v->describe());
  return v->asReal();
}

const Value& required(const Value& map, const std::string& key, const char* expected) {
  const Value* v = map.find(key);
  if (!v)
    throw map.error("expected key '" + key + "' (" + expected +
                    "): not a summary.json "
                    "of `softafford run`?");
  return *v;
}

void readControllerMetrics(const Value& summary, RunRecord& run) {
  const Value* metrics = summary.find("controller_metrics");
  if (!metrics || metrics->isNull()) return;
  if (!metrics->isMap()) throw metrics->error("expected a map NAME -> {mean, max, sum}");
  for (const auto& [name, figures] : metrics->asMap()) {
    if (!figures.isMap()) throw figures.error("expected a map {mean, max, sum}");
    run.controller_metrics[name] =
        ControllerMetric{optionalNumber(figures, "mean"), optionalNumber(figures, "max"),
                         optionalNumber(figures, "sum")};
  }
}

void readResolvedConfig(const fs::path& file, RunRecord& run) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return;
  const Value config = loadYamlFile(file.string());
  if (run.controller == "-")
    if (const Value* controller = config.find("controller"); controller && controller->isMap())
      if (const Value* plugin = controller->find("plugin"); plugin && plugin->isString())
        run.controller = plugin->asString();
  const Value* limits = config.find("limits");
  if (!limits || !limits->isMap()) return;
  const Value* strain = limits->find("strain_limit");
  if (!strain || !strain->isMap()) return;
  run.strain_limit = optionalNumber(*strain, "max");
  run.strain_limit_min = optionalNumber(*strain, "min");
}

}  // namespace

RunRecord readRunRecord(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw fileError(dir, "expected a run directory (the --out DIR of `softafford run`): " +
                             std::string(fs::exists(dir, ec) ? "not a directory" : "not found"));
  const fs::path summary_file = fs::path(dir) / "summary.json";
  if (!fs::is_regular_file(summary_file, ec))
    throw fileError(summary_file.string(),
                    "expected summary.json in the run directory: not found (the run did not "
                    "finish, or DIR is not the --out directory of `softafford run`)");
  // JSON is YAML 1.2 (flow style): the project's YAML reader parses it with locations.
  const Value summary = loadYamlFile(summary_file.string());

  RunRecord run;
  run.dir = dir;
  if (const Value* name = summary.find("name"); name && name->isString())
    run.name = name->asString();
  run.controller = "-";
  if (const Value* plugins = summary.find("plugins"); plugins && plugins->isMap())
    if (const Value* controller = plugins->find("controller"); controller && controller->isString())
      run.controller = controller->asString();
  run.converged = required(summary, "converged", "true or false").asBool();
  run.stop_reason = required(summary, "stop_reason", "a string").asString();
  const std::int64_t steps = required(summary, "steps", "an integer").asInt();
  if (steps < 0) throw summary.at("steps").error("expected >= 0, got " + std::to_string(steps));
  run.steps = static_cast<int>(steps);
  const Value& final_loss = required(summary, "final_loss", "a number");
  if (!final_loss.isNumber())
    throw final_loss.error("expected a number, got " + final_loss.describe());
  run.final_loss = final_loss.asReal();
  run.max_strain = optionalNumber(summary, "max_strain");
  if (const Value* m = summary.find("strain_measure"); m && m->isString())
    run.strain_measure = m->asString();
  run.tracking_error_mean = optionalNumber(summary, "tracking_error_mean");
  if (const Value* n = summary.find("tracking_error_steps"); n && !n->isNull())
    run.tracking_error_steps = static_cast<int>(n->asInt());
  if (const Value* timing = summary.find("timing_ms"); timing && timing->isMap())
    if (const Value* control = timing->find("control"); control && control->isMap())
      run.control_ms_mean = optionalNumber(*control, "mean");
  readControllerMetrics(summary, run);
  readResolvedConfig(fs::path(dir) / "config.resolved.yaml", run);
  run.has_log = fs::is_regular_file(fs::path(dir) / "log.csv", ec);
  return run;
}

}  // namespace softafford::core
