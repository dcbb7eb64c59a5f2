// Test helpers: a validated `ur` section from YAML text, and the test transform.
#pragma once

#include <stdexcept>
#include <string>

#include "softafford/config_error.hpp"
#include "ur_schema.hpp"
#include "yaml_value.hpp"

namespace softafford::ur::test {

/// The transform of every test: R = 90 degrees about z, t = (0.5, -0.2, 0.3) m, so that the
/// tissue point (x, y, z) is the base point (0.5 - y, -0.2 + x, 0.3 + z).
inline const char* kTransformYaml =
    "tissue_to_base: {rotation: [0, -1, 0, 1, 0, 0, 0, 0, 1], translation: [0.5, -0.2, 0.3]}\n"
    "limits: {max_step: 0.001, max_speed: 0.1, max_acceleration: 20.0,\n"
    "         workspace_min: [0.3, -0.4, 0.2], workspace_max: [0.7, 0.0, 0.5]}\n";

/// Parses `yaml` and validates it against the ur schema; throws ConfigError.
inline Value urSection(const std::string& yaml) {
  Value v = core::parseYamlString(yaml, "test.yaml");
  std::vector<Diagnostic> diagnostics;
  urSchema()->validate(v, "ur", diagnostics);
  if (!diagnostics.empty()) throw ConfigError(diagnostics);
  return v;
}

}  // namespace softafford::ur::test
