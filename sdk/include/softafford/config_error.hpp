// Configuration errors: anchored to the YAML source, collected before anything is built.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "softafford/export.hpp"
#include "softafford/source_location.hpp"

namespace softafford {

/// One configuration problem. Printed as
/// `FILE:LINE:COL: error: <key path> (<plugin>): <message>`.
struct Diagnostic {
  SourceLocation location;
  std::string key_path;  ///< e.g. "model.mesh.spacing", "features[1].markers"
  std::string plugin;    ///< plugin name of the section, or "pipeline" for top-level keys
  std::string message;   ///< what was expected, and what was given

  std::string str() const;
};

/// `text` as echoed into a one-line message: control characters escaped (\n, \t, \x01), and
/// beyond `limit` bytes cut (never inside a UTF-8 sequence) with "... (N bytes)" appended, so
/// that a 100 KB value cannot make a 100 KB error line.
SOFTAFFORD_API std::string abbreviate(const std::string& text, std::size_t limit = 40);

/// Thrown for invalid configuration; carries one or more diagnostics. Plugins throw it
/// (usually through Value::error) from their factories for checks a schema cannot express;
/// the core maps it to exit status 2.
class SOFTAFFORD_API ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  ~ConfigError() override;  // out of line: type info lives in the SDK library
  explicit ConfigError(Diagnostic diagnostic);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Thrown for faults while running (solver divergence, hardware fault, I/O); exit status 3.
class SOFTAFFORD_API RuntimeFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~RuntimeFault() override;
};

}  // namespace softafford
