// Internal helpers shared by the parameter-schema sources (not installed).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "softafford/config_error.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/value.hpp"

namespace softafford::schema_detail {

/// Everything one validation pass needs besides the value: where to report, and how.
struct Context {
  const std::string& plugin;
  std::vector<Diagnostic>& out;
  const std::string& base_dir;
  const NestedPluginValidator& nested;

  void report(const Value& at, std::string message) const {
    out.push_back(Diagnostic{at.location(), at.path(), plugin, std::move(message)});
  }
  /// A problem with `key` of `map` that is absent: anchored where the map is named (its key,
  /// or the map itself for a list entry or the document root).
  void reportMissing(const Value& map, const std::string& key, std::string message) const {
    const std::string path = map.path().empty() ? key : map.path() + "." + key;
    out.push_back(Diagnostic{map.keyLocation(), path, plugin, std::move(message)});
  }
};

/// A number for messages: the shortest exact rendering, "10000", "0.5", "1e-09".
std::string formatNumber(double x);
/// What a message says was given: `string "abc"`, `integer 3`, `null`, `list [1, 2]`.
std::string given(const Value& v);
/// "a, b, c".
std::string joinWords(const std::vector<std::string>& words, const std::string& separator = ", ");
/// Replaces `v` by `replacement`, keeping v's location, key location, path and default mark.
void replaceKeepingOrigin(Value& v, Value replacement);

/// "2 to 3 numbers", "3 numbers", "at least 1 number", "numbers".
std::string countPhrase(int min_size, int max_size, const std::string& noun);
/// "real", "real vector of 2 to 3", "one of step, static", "model plugin", ...
std::string typePhrase(const ParameterSpec& spec);
/// The lengths of ParameterSpec::lengthInDimensions(): "d", "d or d*markers", "2*d".
std::string dimensionPhrase(const ParameterSpec& spec);
/// "> 0", ">= 0 and <= 1", or "" without bounds.
std::string boundsPhrase(const ParameterSpec& spec);

/// Checks a list of numbers of size [min_size, max_size] (max -1: unbounded), converting
/// integers to reals in place (after calling `each`, if given, on every number as written).
/// Numbers must be finite (NaN never; .inf and -.inf only with `allow_infinite`).
/// Reports every problem; returns false if there was one.
bool checkNumberVector(Value& v, int min_size, int max_size, const std::string& unit,
                       const Context& ctx, const std::function<void(const Value&)>& each = {},
                       bool allow_infinite = false);

/// Structural checks for ParameterType::NodeSet and ::PointRefs (see parameter_schema.hpp).
void checkNodeSet(Value& v, const Context& ctx);
void checkPointRefs(Value& v, const Context& ctx);

/// Reports keys of `map` not in `valid` (anchored at the key, with a suggestion).
/// `what` names the map in messages, e.g. "node selector".
void reportUnknownKeys(const Value& map, const std::vector<std::string>& valid,
                       const std::string& what, const Context& ctx);

}  // namespace softafford::schema_detail
