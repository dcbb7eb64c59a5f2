#include "core_owned_keys.hpp"

#include "pipeline_schema.hpp"

namespace softafford::core {
namespace {

CoreOwnedKey limitKey(const std::string& name, const std::string& how) {
  return {name, "limits." + name,
          "`" + name + "` moved to the pipeline's `limits:` section (limits." + name + ")", how};
}

}  // namespace

const std::vector<CoreOwnedKey>& coreOwnedKeys(PluginKind kind) {
  static const std::string action =
      "ControlInput::limits.max_action_norm, the per-step bound min(max_action_norm, "
      "max_speed * dt); the safety filter clamps every action to it";
  static const std::vector<CoreOwnedKey> controller = {
      limitKey("max_action_norm", action),
      limitKey("max_speed", action),
      limitKey("strain_limit", "ControlInput::limits.strain"),
  };
  static const std::vector<CoreOwnedKey> sensor = {
      limitKey("sensor_timeout", "read by the core's stale-sensor check; the plugin is not told"),
  };
  static const std::vector<CoreOwnedKey> actuator = {
      {"contacts", "actuator_contacts",
       "`contacts` moved to the pipeline's `actuator_contacts:` (one list of contact indices "
       "per `actuators` entry, e.g. `actuator_contacts: [[0], [1]]`)",
       "the rest positions of its contacts, in Actuator::configureContacts()"},
  };
  static const std::vector<CoreOwnedKey> none;
  switch (kind) {
    case PluginKind::Controller:
      return controller;
    case PluginKind::SimulatedWorld:
    case PluginKind::SensorSource:
      return sensor;
    case PluginKind::Actuator:
      return actuator;
    default:
      return none;
  }
}

const ParameterSpec* pipelineSpec(const std::string& where) {
  const ParameterSchema* schema = pipelineSchema().get();
  const ParameterSpec* spec = nullptr;
  std::size_t start = 0;
  while (schema) {
    const std::size_t dot = where.find('.', start);
    spec = schema->find(where.substr(start, dot - start));
    if (!spec || dot == std::string::npos) return spec;
    schema = spec->subSchema().get();
    start = dot + 1;
  }
  return nullptr;
}

void checkCoreOwnedKeys(const ParameterSchema& schema, Value& section, PluginKind kind,
                        const std::string& plugin, std::vector<Diagnostic>& out) {
  const Value* plugin_entry = section.find("plugin");
  for (const CoreOwnedKey& key : coreOwnedKeys(kind)) {
    if (schema.find(key.name)) {
      out.push_back({plugin_entry ? plugin_entry->location() : section.location(),
                     plugin_entry ? plugin_entry->path() : section.path(), plugin,
                     "plugin '" + plugin + "' declares the key `" + key.name +
                         "`, which shadows the core's `" + key.where + "` (" + key.how +
                         "): a plugin may not declare a key the core owns; rename it in the "
                         "plugin's schema"});
      continue;
    }
    if (const Value* written = section.find(key.name)) {
      out.push_back({written->keyLocation(), written->path(), plugin, key.moved});
      section.erase(key.name);
    }
  }
}

}  // namespace softafford::core
