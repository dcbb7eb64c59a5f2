#include "config_anchor.hpp"

namespace softafford::core {

ConfigError anchoredAt(const ConfigError& error, const Value& at) {
  std::vector<Diagnostic> diagnostics = error.diagnostics();
  for (Diagnostic& d : diagnostics) {
    if (d.location.line > 0) continue;
    d.location = at.location().line > 0 ? at.location() : at.keyLocation();
    if (d.key_path.empty() || d.key_path == at.path().substr(at.path().rfind('.') + 1))
      d.key_path = at.path();
  }
  return ConfigError(std::move(diagnostics));
}

ConfigError fileError(const std::string& file, const std::string& message) {
  Diagnostic d;
  d.location.file = file;
  d.message = message;
  return ConfigError(d);
}

}  // namespace softafford::core
