// Keys the core owns for a kind of plugin section. They live at the pipeline's top level
// (`limits:`, `actuator_contacts:`), never inside a plugin's section: the core reads them and
// hands them to the plugin typed (ControlInput::limits, Actuator::configureContacts). A
// plugin whose schema declares one shadows the core's key (a configuration error); the key
// written inside the plugin's section (where it lived before) is rejected with where it went.
#pragma once

#include <string>
#include <vector>

#include "softafford/config_error.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_kind.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

struct CoreOwnedKey {
  std::string name;   ///< the key as once written inside the plugin's section
  std::string where;  ///< the pipeline key path it lives at now, e.g. "limits.max_speed"
  std::string moved;  ///< the message for the old spelling: where the key went
  std::string how;    ///< how a plugin of this kind gets it
};

/// The keys the core owns for plugin sections of `kind` (none for most kinds).
const std::vector<CoreOwnedKey>& coreOwnedKeys(PluginKind kind);

/// The spec of a pipeline key path ("limits.max_speed", "actuator_contacts"), or null.
const ParameterSpec* pipelineSpec(const std::string& where);

/// For a top-level plugin section of `kind` validated against `schema` (plugin `plugin`):
/// reports each core key the schema declares (at `plugin:`) and each core key written in the
/// section (at the key, saying where it went; the key is then erased, so that the schema
/// does not report it a second time as unknown).
void checkCoreOwnedKeys(const ParameterSchema& schema, Value& section, PluginKind kind,
                        const std::string& plugin, std::vector<Diagnostic>& out);

}  // namespace softafford::core
