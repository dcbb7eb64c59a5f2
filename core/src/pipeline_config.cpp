#include "pipeline_config.hpp"

#include <filesystem>
#include <optional>

#include "actuator_contacts.hpp"
#include "core_owned_keys.hpp"
#include "pipeline_limits.hpp"
#include "pipeline_schema.hpp"
#include "yaml_value.hpp"

namespace softafford::core {

namespace {

void checkSources(const Value& root, std::vector<Diagnostic>& out) {
  const bool world = root.has("world"), sensor = root.has("sensor"),
             actuators = root.has("actuators");
  if (world && (sensor || actuators)) {
    const Value& extra = sensor ? root.at("sensor") : root.at("actuators");
    out.push_back({extra.keyLocation(), extra.path(), "pipeline",
                   "give either `world` or `sensor` with `actuators`, not both"});
  } else if (!world && !(sensor && actuators)) {
    out.push_back({root.location(), "", "pipeline",
                   "missing `world` (a simulated world), or `sensor` and `actuators` (the bench)"});
  }
}

/// A run without a criterion could never be achieved: it must say it is a fixed-duration run.
void checkStop(const Value& root, std::vector<Diagnostic>& out) {
  const Value* stop = root.find("stop");
  if (!stop || !stop->isMap()) return;  // the schema reported it
  bool criterion = false;
  for (const char* key : {"loss_below", "feature_error_below", "loss_reduction"})
    criterion = criterion || stop->has(key);
  const bool fixed = stop->has("fixed_duration") && stop->at("fixed_duration").isBool() &&
                     stop->getBool("fixed_duration");
  std::string message;
  if (!criterion && !fixed)
    message =
        "no stop criterion: the run could never count as achieved; give loss_below, "
        "feature_error_below or loss_reduction, or `fixed_duration: true` for a run of "
        "max_steps steps that counts as achieved at the end";
  else if (criterion && fixed)
    message = "fixed_duration: true runs all max_steps; it cannot be combined with a criterion";
  if (message.empty()) return;
  const ConfigError e = fixed ? stop->errorAt("fixed_duration", message, "pipeline")
                              : root.errorAt("stop", message, "pipeline");
  out.insert(out.end(), e.diagnostics().begin(), e.diagnostics().end());
}

}  // namespace

PipelineConfig loadPipelineConfig(const std::string& file,
                                  const std::vector<std::string>& overrides,
                                  PluginRegistry& registry) {
  PipelineConfig config;
  config.file = file;
  config.base_dir = std::filesystem::path(file).parent_path().string();
  config.root = loadYamlFile(file);

  std::vector<Diagnostic> problems;
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    try {
      applyOverride(config.root, overrides[i], static_cast<int>(i) + 1);
    } catch (const ConfigError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!problems.empty()) throw ConfigError(problems);
  if (!config.root.isMap()) throw config.root.error("expected a map of pipeline keys", "pipeline");
  for (const char* key : {"stop", "limits", "output"})
    if (!config.root.find(key)) config.root.set(key, Value::map({}, config.root.location()));
  config.root.assignPaths("");

  auto validate_section = [&registry, &config](Value& section, PluginKind kind,
                                               std::vector<Diagnostic>& out) {
    registry.validateSection(section, kind, out, config.base_dir, &checkCoreOwnedKeys);
  };
  const ChoiceResolution choices =
      resolveChoiceSections(config.root, *pipelineSchema(), validate_section, problems);
  config.choices = choices.choices;
  // `contacts: auto` (the affordance ranking chooses them): the schema checks the rest with an
  // empty list in its place.
  std::optional<Value> auto_contacts;
  if (const Value* c = config.root.find("contacts"); c && isAutoContacts(config.root)) {
    auto_contacts = *c;
    config.root.set("contacts", Value::list({}, c->location()));
  }
  std::vector<Diagnostic> schema_problems;
  pipelineSchema()->validate(config.root, "pipeline", schema_problems, config.base_dir,
                             validate_section);
  if (auto_contacts) {
    config.root.set("contacts", *auto_contacts);
    const Value* affordance = config.root.find("affordance");
    if (!affordance || !affordance->isMap() || !affordance->has("candidates") ||
        !affordance->has("contacts_per_combination"))
      problems.push_back(config.root.at("contacts")
                             .error("`auto` needs an `affordance:` section with `candidates` and "
                                    "`contacts_per_combination`",
                                    "pipeline")
                             .diagnostics()
                             .front());
  }
  for (Diagnostic& d : schema_problems)
    if (!underAnyPath(d.key_path, choices.failed_paths)) problems.push_back(std::move(d));
  checkSources(config.root, problems);
  checkStop(config.root, problems);
  checkLimits(config.root, problems);
  checkActuatorContacts(config.root, problems);
  if (!problems.empty()) throw ConfigError(problems);
  return config;
}

}  // namespace softafford::core
