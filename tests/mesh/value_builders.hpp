// Building located configuration values by hand (as the YAML loader would).
#pragma once

#include <string>
#include <vector>

#include "softafford/value.hpp"

namespace softafford::mesh_test {

/// A location in a fictitious "test.yaml".
inline SourceLocation at(int line, int column = 3) {
  return {"test.yaml", line, column};
}

inline Value integers(std::vector<std::int64_t> xs, int line) {
  Value v = Value::integers(xs, at(line));
  for (auto& item : v.asList()) item.setLocation(at(line, 5));
  return v;
}
inline Value reals(std::vector<double> xs, int line) {
  Value v = Value::reals(xs, at(line));
  for (auto& item : v.asList()) item.setLocation(at(line, 5));
  return v;
}
/// A one-key map located where its value is.
inline Value entry(const std::string& key, Value v) {
  const SourceLocation location = v.location();
  return Value::map({{key, std::move(v)}}, location);
}
/// Sets the key paths below `root` (e.g. "model.mesh").
inline Value rooted(Value v, const std::string& root) {
  v.assignPaths(root);
  return v;
}

}  // namespace softafford::mesh_test
