// Where a configuration value came from, for error messages.
#pragma once

#include <string>

namespace softafford {

/// A position in a configuration source. Line and column are 1-based; line 0 means
/// "no position known" (a default value, or a value built in code).
struct SourceLocation {
  std::string file;  ///< file path as given, or a description such as "--set #2"
  int line = 0;
  int column = 0;

  /// "FILE:LINE:COL", or "FILE" when no line is known.
  std::string str() const;
};

}  // namespace softafford
