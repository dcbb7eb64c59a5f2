// A configuration value tree (what a YAML document holds), with source locations.
//
// Plugins receive their parameters as a Value of type Map, already validated against their
// schema and with every default filled in, so the typed getters below only fail for keys the
// schema does not declare (a programming error, reported as ConfigError all the same).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "softafford/config_error.hpp"
#include "softafford/source_location.hpp"
#include "softafford/types.hpp"

namespace softafford {

class Value {
 public:
  enum class Type { Null, Bool, Int, Real, String, List, Map };
  using MapEntries = std::vector<std::pair<std::string, Value>>;  // in source order

  Value() = default;
  static Value null(SourceLocation loc = {});
  static Value boolean(bool b, SourceLocation loc = {});
  static Value integer(std::int64_t i, SourceLocation loc = {});
  static Value real(double x, SourceLocation loc = {});
  static Value string(std::string s, SourceLocation loc = {});
  static Value list(std::vector<Value> items = {}, SourceLocation loc = {});
  static Value map(MapEntries entries = {}, SourceLocation loc = {});
  /// Convenience: a list of reals / integers.
  static Value reals(const std::vector<double>& xs, SourceLocation loc = {});
  static Value integers(const std::vector<std::int64_t>& xs, SourceLocation loc = {});

  Type type() const { return type_; }
  bool isNull() const { return type_ == Type::Null; }
  bool isBool() const { return type_ == Type::Bool; }
  bool isInt() const { return type_ == Type::Int; }
  bool isNumber() const { return type_ == Type::Int || type_ == Type::Real; }
  bool isString() const { return type_ == Type::String; }
  bool isList() const { return type_ == Type::List; }
  bool isMap() const { return type_ == Type::Map; }
  static const char* typeName(Type t);  ///< "null", "bool", "integer", "real", ...
  /// The shortest text that reads back as exactly `x`, with a '.' or exponent kept so that
  /// a real never looks like an integer (".nan", ".inf" and "-.inf" for non-finite values).
  static std::string formatReal(double x);
  /// A short rendering for messages, e.g. `"abc"`, `3`, `[1, 2]`, `{...}`.
  std::string describe() const;

  /// Where this value was written, and its key path from the document root
  /// (e.g. "model.mesh.size[1]"); set by the parser and kept through validation.
  const SourceLocation& location() const { return location_; }
  const std::string& path() const { return path_; }
  void setLocation(SourceLocation loc) { location_ = std::move(loc); }
  /// For a value stored in a map: where its key was written (unknown-key errors point
  /// there); otherwise the same as location().
  const SourceLocation& keyLocation() const {
    return key_location_.line > 0 ? key_location_ : location_;
  }
  void setKeyLocation(SourceLocation loc) { key_location_ = std::move(loc); }
  void setPath(std::string path) { path_ = std::move(path); }
  /// Sets the path of this value and, recursively, of its children.
  void assignPaths(const std::string& root_path);

  /// Whether the user wrote this value: false for one ParameterSchema::validate filled in
  /// from a schema default (and for everything inside it), true for one written in the
  /// configuration (file or --set) or built in code.
  bool isDefault() const { return is_default_; }
  /// Marks this value and, recursively, its children as a schema default (or not).
  void markDefault(bool is_default = true);
  /// For a map: `key` is present, not null, and written by the user (not a schema default).
  bool written(const std::string& key) const;

  // Scalar access: throws ConfigError (at this value's location) on a type mismatch.
  bool asBool() const;
  std::int64_t asInt() const;
  double asReal() const;  ///< accepts Int too
  const std::string& asString() const;
  const std::vector<Value>& asList() const;
  std::vector<Value>& asList();
  const MapEntries& asMap() const;
  MapEntries& asMap();

  // Map access.
  bool has(const std::string& key) const;  ///< present and not null
  const Value* find(const std::string& key) const;
  Value* find(const std::string& key);
  const Value& at(const std::string& key) const;  ///< throws ConfigError if absent
  /// Inserts or replaces `key`.
  void set(const std::string& key, Value v);
  void erase(const std::string& key);

  // Typed getters on a Map (the common case in plugin factories).
  bool getBool(const std::string& key) const { return at(key).asBool(); }
  std::int64_t getInt(const std::string& key) const { return at(key).asInt(); }
  double getReal(const std::string& key) const { return at(key).asReal(); }
  const std::string& getString(const std::string& key) const { return at(key).asString(); }
  Vector getVector(const std::string& key) const { return at(key).asVector(); }
  std::vector<int> getIntList(const std::string& key) const { return at(key).asIntList(); }

  /// A list of numbers as an Eigen vector; a single number gives a vector of size 1.
  Vector asVector() const;
  /// A list of integers (or one integer).
  std::vector<int> asIntList() const;

  /// A ConfigError anchored at this value: `loc: error: <path> (<plugin>): <message>`.
  ConfigError error(const std::string& message, const std::string& plugin = {}) const;
  /// The same for a key of this map (anchored at the key's value, or at this map if absent).
  ConfigError errorAt(const std::string& key, const std::string& message,
                      const std::string& plugin = {}) const;

 private:
  Type type_ = Type::Null;
  bool bool_ = false;
  std::int64_t int_ = 0;
  double real_ = 0.0;
  std::string string_;
  std::vector<Value> list_;
  MapEntries map_;
  SourceLocation location_;
  SourceLocation key_location_;
  std::string path_;
  bool is_default_ = false;
};

}  // namespace softafford
