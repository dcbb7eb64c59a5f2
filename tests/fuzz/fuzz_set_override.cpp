// Fuzz target: one `--set KEY=VALUE` override applied to a small configuration. Any input is
// applied or fails with ConfigError located at "--set #1:1:COL". Hangs, crashes and other
// exceptions are findings.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "yaml_value.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softafford;
  static const Value base = core::parseYamlString(
      "name: demo\nmodel: {plugin: pd, mesh: {size: [0.1, 0.1]}, fixed: [0, 1]}\n"
      "features:\n  - {plugin: distance, markers: [0, 1]}\n",
      "base.yaml");
  // A command-line argument cannot hold a NUL byte: the assignment ends at the first one.
  const std::string assignment(reinterpret_cast<const char*>(data), size);
  Value root = base;
  try {
    core::applyOverride(root, assignment.substr(0, assignment.find('\0')), 1);
  } catch (const ConfigError& e) {
    fuzz::expectLocated(e.what(), "--set #1:1:");
  }
  return 0;
}
