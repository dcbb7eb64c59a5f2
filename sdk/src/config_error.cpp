#include "softafford/config_error.hpp"

#include <numeric>

namespace softafford {

std::string Diagnostic::str() const {
  std::string out = location.str() + ": error: ";
  std::string subject = key_path;
  if (!plugin.empty()) subject += (subject.empty() ? "(" : " (") + plugin + ")";
  if (!subject.empty()) out += subject + ": ";
  return out + message;
}

namespace {
std::string joinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) {
    if (!text.empty()) text += "\n";
    text += d.str();
  }
  return text;
}
}  // namespace

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

ConfigError::ConfigError(Diagnostic diagnostic)
    : ConfigError(std::vector<Diagnostic>{std::move(diagnostic)}) {}

ConfigError::~ConfigError() = default;
RuntimeFault::~RuntimeFault() = default;

}  // namespace softafford
