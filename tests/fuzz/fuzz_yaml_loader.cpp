// Fuzz target: the pipeline YAML loader (text -> Value). Any input either loads, and then
// round-trips through toYaml unchanged, or fails with ConfigError located in the file. Hangs,
// crashes and other exceptions are findings.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "yaml_value.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softafford;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Value loaded;
  try {
    loaded = core::parseYamlString(text, "fuzz.yaml");
  } catch (const ConfigError& e) {
    fuzz::expectLocated(e.what(), "fuzz.yaml:");
    return 0;
  }
  const std::string emitted = core::toYaml(loaded);
  try {
    const Value again = core::parseYamlString(emitted, "emitted.yaml");
    if (core::toYaml(again) != emitted) fuzz::fail("toYaml does not round-trip", emitted);
  } catch (const ConfigError& e) {
    fuzz::fail("toYaml output does not load", std::string(e.what()) + "\n" + emitted);
  }
  return 0;
}
