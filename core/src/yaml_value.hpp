// YAML (yaml-cpp) <-> softafford::Value, with source locations for error messages.
#pragma once

#include <string>

#include "softafford/source_location.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

/// Parses a YAML file into a Value tree with 1-based locations (file, line, col) on every value
/// and key, and key paths assigned. Aliases are copied; YAML 1.1 merge keys (`<<: *a` or
/// `<<: [*a, *b]`) insert the merged maps' entries where `<<` stands, keys written in the map
/// winning, then earlier maps; merged values keep the locations where they were written.
/// Throws ConfigError (with FILE:LINE:COL where known) for a missing or unreadable file, an
/// empty file, malformed YAML (yaml-cpp's mark), binary content / invalid UTF-8 / NUL bytes,
/// anything after the first document, duplicate keys, lists and maps nested deeper than
/// kMaxYamlNesting, an undefined alias, or a top level that is not a map. The work is linear
/// in the size of the text (plus what aliases copy, at most 100,000 values).
Value loadYamlFile(const std::string& path);
/// The same for text already in memory; `source_name` is the file name used in locations.
Value parseYamlString(const std::string& text, const std::string& source_name);

/// Applies one `--set a.b[2].c=VALUE` override (VALUE parsed as YAML flow, e.g. [77,118] or
/// adaptive). List indices are 0-based and must exist. Creates missing map keys (validation then
/// reports unknown ones). Every value it creates is located at file "--set #<index>" (index
/// 1-based), line 1, column = 1-based offset in the argument (the key segment for keys, the
/// value start for values). Throws ConfigError at that location for a malformed assignment (no
/// '=', empty key, bad index, indexing into a scalar, unparsable VALUE).
void applyOverride(Value& root, const std::string& assignment, int index);

/// Renders a Value as block YAML (for config.resolved.yaml); round-trips through
/// parseYamlString: reals keep a '.' or exponent and all 17 significant digits when needed.
std::string toYaml(const Value& value);

/// YAML 1.2 core-schema resolution of a plain (unquoted) scalar: null (~, null, empty),
/// bool (true/false), decimal integer, real (1.5, 1e-3, .inf, .nan), else string. Throws
/// ConfigError at `loc` for an integer that does not fit in 64 bits or a real that overflows.
Value resolvePlainScalar(const std::string& text, const SourceLocation& loc);

}  // namespace softafford::core
