// Loading and validating a pipeline file: everything `validate` checks.
#pragma once

#include <string>
#include <vector>

#include "choice_sections.hpp"
#include "plugin_registry.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

struct PipelineConfig {
  std::string file;                 ///< the YAML file as given
  std::string base_dir;             ///< its folder, for relative paths
  Value root;                       ///< validated, with every default filled in; every choice
                                    ///< section replaced by its chosen alternative
  std::vector<ChoiceMade> choices;  ///< the choice sections (choice_sections.hpp), file order
};

/// Whether the root's `contacts:` is `auto` (chosen by the affordance ranking at build time).
inline bool isAutoContacts(const Value& root) {
  const Value* c = root.find("contacts");
  return c && c->isString() && c->asString() == "auto";
}

/// Reads `file`, applies `--set` overrides in order, resolves choice sections (every
/// alternative validated, the chosen one put in place; choice_sections.hpp), validates the
/// top level and every
/// plugin section (loading the plugins named; no plugin section may hold or declare a key
/// the core owns, core_owned_keys.hpp), and checks cross-key rules (a world, or a sensor
/// with actuators; a bound in `limits:`; `actuator_contacts:`). Every problem is reported in
/// one ConfigError.
PipelineConfig loadPipelineConfig(const std::string& file,
                                  const std::vector<std::string>& overrides,
                                  PluginRegistry& registry);

}  // namespace softafford::core
