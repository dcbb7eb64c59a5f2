// Configuration errors: anchored to the YAML source, collected before anything is built.
#pragma once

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
