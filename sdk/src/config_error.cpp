#include "softafford/config_error.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace softafford {

namespace {

/// The first `limit` bytes of `text` without splitting a UTF-8 sequence.
std::string utf8Prefix(const std::string& text, std::size_t limit) {
  std::size_t cut = std::min(limit, text.size());
  while (cut > 0 && cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80)
    --cut;
  return text.substr(0, cut);
}

}  // namespace

std::string abbreviate(const std::string& text, std::size_t limit) {
  std::string out;
  for (const char c : utf8Prefix(text, limit)) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  if (text.size() > limit) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string Diagnostic::str() const {
  std::string out = location.str() + ": error: ";
  std::string subject = key_path;
  if (!plugin.empty()) subject += (subject.empty() ? "(" : " (") + plugin + ")";
  if (!subject.empty()) out += subject + ": ";
  // A safety net for values echoed whole: no diagnostic line grows without bound.
  constexpr std::size_t kMaxMessage = 4096;
  if (message.size() <= kMaxMessage) return out + message;
  return out + utf8Prefix(message, kMaxMessage) + "... (message of " +
         std::to_string(message.size()) + " bytes cut)";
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
