#include "softafford/value.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace softafford {
namespace {

std::string formatRealText(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);  // shortest exact
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return text;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
      out += hex;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// A map key as a message shows it: as written when it is a plain name, else quoted (so that a
/// key holding a line break or a control character cannot break a diagnostic's line).
std::string keyText(const std::string& key) {
  const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u >= 0x80 || std::isalnum(u) || c == '_' || c == '-' || c == '.' || c == '/';
  });
  return plain ? key : quoted(key);
}

constexpr std::size_t kDescribeLimit = 60;

std::string describeLimited(const Value& v, std::size_t limit);

std::string describeItems(const Value& v, std::size_t limit) {
  std::string out = v.isList() ? "[" : "{";
  const std::size_t count = v.isList() ? v.asList().size() : v.asMap().size();
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) out += ", ";
    if (out.size() >= limit) {
      out += "...";
      break;
    }
    if (v.isList()) {
      out += describeLimited(v.asList()[i], limit - out.size());
    } else {
      const auto& [key, child] = v.asMap()[i];
      out += keyText(key) + ": ";
      out += out.size() >= limit ? std::string("...") : describeLimited(child, limit - out.size());
    }
  }
  return out + (v.isList() ? "]" : "}");
}

std::string describeLimited(const Value& v, std::size_t limit) {
  switch (v.type()) {
    case Value::Type::Null:
      return "null";
    case Value::Type::Bool:
      return v.asBool() ? "true" : "false";
    case Value::Type::Int:
      return std::to_string(v.asInt());
    case Value::Type::Real:
      return formatRealText(v.asReal());
    case Value::Type::String: {
      std::string s = quoted(v.asString());
      if (s.size() > limit + 2) {
        std::size_t cut = limit;  // never split a UTF-8 sequence
        while (cut > 1 && (static_cast<unsigned char>(s[cut]) & 0xc0) == 0x80) --cut;
        s = s.substr(0, cut) + "...\"";
      }
      return s;
    }
    case Value::Type::List:
    case Value::Type::Map:
      return describeItems(v, limit);
  }
  return "?";
}

/// "string \"abc\"", "integer 3", "null", "list [1, 2]" — what a message says was given.
std::string given(const Value& v) {
  if (v.isNull()) return "null";
  return std::string(Value::typeName(v.type())) + " " + v.describe();
}

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace

Value Value::null(SourceLocation loc) {
  Value v;
  v.location_ = std::move(loc);
  return v;
}

Value Value::boolean(bool b, SourceLocation loc) {
  Value v = null(std::move(loc));
  v.type_ = Type::Bool;
  v.bool_ = b;
  return v;
}

Value Value::integer(std::int64_t i, SourceLocation loc) {
  Value v = null(std::move(loc));
  v.type_ = Type::Int;
  v.int_ = i;
  return v;
}

Value Value::real(double x, SourceLocation loc) {
  Value v = null(std::move(loc));
  v.type_ = Type::Real;
  v.real_ = x;
  return v;
}

Value Value::string(std::string s, SourceLocation loc) {
  Value v = null(std::move(loc));
  v.type_ = Type::String;
  v.string_ = std::move(s);
  return v;
}

Value Value::list(std::vector<Value> items, SourceLocation loc) {
  Value v = null(std::move(loc));
  v.type_ = Type::List;
  v.list_ = std::move(items);
  return v;
}

Value Value::map(MapEntries entries, SourceLocation loc) {
  Value v = null(std::move(loc));
  v.type_ = Type::Map;
  v.map_ = std::move(entries);
  return v;
}

Value Value::reals(const std::vector<double>& xs, SourceLocation loc) {
  std::vector<Value> items;
  items.reserve(xs.size());
  for (double x : xs) items.push_back(real(x, loc));
  return list(std::move(items), std::move(loc));
}

Value Value::integers(const std::vector<std::int64_t>& xs, SourceLocation loc) {
  std::vector<Value> items;
  items.reserve(xs.size());
  for (std::int64_t x : xs) items.push_back(integer(x, loc));
  return list(std::move(items), std::move(loc));
}

const char* Value::typeName(Type t) {
  switch (t) {
    case Type::Null:
      return "null";
    case Type::Bool:
      return "bool";
    case Type::Int:
      return "integer";
    case Type::Real:
      return "real";
    case Type::String:
      return "string";
    case Type::List:
      return "list";
    case Type::Map:
      return "map";
  }
  return "unknown";
}

std::string Value::describe() const {
  return describeLimited(*this, kDescribeLimit);
}

void Value::assignPaths(const std::string& root_path) {
  path_ = root_path;
  if (type_ == Type::List) {
    for (std::size_t i = 0; i < list_.size(); ++i)
      list_[i].assignPaths(root_path + "[" + std::to_string(i) + "]");
  } else if (type_ == Type::Map) {
    for (auto& [key, child] : map_) child.assignPaths(childPath(root_path, key));
  }
}

void Value::markDefault(bool is_default) {
  is_default_ = is_default;
  for (Value& item : list_) item.markDefault(is_default);
  for (auto& [key, child] : map_) child.markDefault(is_default);
}

bool Value::written(const std::string& key) const {
  const Value* v = find(key);
  return v != nullptr && !v->isNull() && !v->isDefault();
}

bool Value::asBool() const {
  if (type_ != Type::Bool) throw error("expected true or false, got " + given(*this));
  return bool_;
}

std::int64_t Value::asInt() const {
  if (type_ != Type::Int) throw error("expected an integer, got " + given(*this));
  return int_;
}

double Value::asReal() const {
  if (type_ == Type::Int) return static_cast<double>(int_);
  if (type_ != Type::Real) throw error("expected a real number, got " + given(*this));
  return real_;
}

const std::string& Value::asString() const {
  if (type_ != Type::String) throw error("expected a string, got " + given(*this));
  return string_;
}

const std::vector<Value>& Value::asList() const {
  if (type_ != Type::List) throw error("expected a list, got " + given(*this));
  return list_;
}

std::vector<Value>& Value::asList() {
  if (type_ != Type::List) throw error("expected a list, got " + given(*this));
  return list_;
}

const Value::MapEntries& Value::asMap() const {
  if (type_ != Type::Map) throw error("expected a map, got " + given(*this));
  return map_;
}

Value::MapEntries& Value::asMap() {
  if (type_ != Type::Map) throw error("expected a map, got " + given(*this));
  return map_;
}

bool Value::has(const std::string& key) const {
  const Value* v = find(key);
  return v != nullptr && !v->isNull();
}

const Value* Value::find(const std::string& key) const {
  if (type_ != Type::Map) return nullptr;
  for (const auto& [k, v] : map_)
    if (k == key) return &v;
  return nullptr;
}

Value* Value::find(const std::string& key) {
  if (type_ != Type::Map) return nullptr;
  for (auto& [k, v] : map_)
    if (k == key) return &v;
  return nullptr;
}

const Value& Value::at(const std::string& key) const {
  if (type_ != Type::Map) throw error("expected a map with key '" + key + "', got " + given(*this));
  const Value* v = find(key);
  if (v == nullptr) throw errorAt(key, "missing key '" + key + "'");
  return *v;
}

void Value::set(const std::string& key, Value v) {
  if (type_ == Type::Null) type_ = Type::Map;  // a null becomes an empty map
  if (type_ != Type::Map)
    throw error("cannot set key '" + key + "' on a " + typeName(type_) + " (expected a map)");
  v.assignPaths(childPath(path_, key));
  if (Value* existing = find(key)) {
    if (v.key_location_.line <= 0) v.key_location_ = existing->key_location_;
    *existing = std::move(v);
  } else {
    map_.emplace_back(key, std::move(v));
  }
}

void Value::erase(const std::string& key) {
  if (type_ != Type::Map) return;
  for (auto it = map_.begin(); it != map_.end(); ++it) {
    if (it->first == key) {
      map_.erase(it);
      return;
    }
  }
}

Vector Value::asVector() const {
  if (isNumber()) return Vector::Constant(1, asReal());
  if (type_ != Type::List) throw error("expected a list of numbers, got " + given(*this));
  Vector out(static_cast<Index>(list_.size()));
  for (std::size_t i = 0; i < list_.size(); ++i) {
    const Value& item = list_[i];
    if (!item.isNumber()) throw item.error("expected a number, got " + given(item));
    out[static_cast<Index>(i)] = item.asReal();
  }
  return out;
}

std::vector<int> Value::asIntList() const {
  auto toInt = [](const Value& item) {
    if (!item.isInt()) throw item.error("expected an integer, got " + given(item));
    const std::int64_t i = item.int_;
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
      throw item.error("integer " + std::to_string(i) + " is out of range");
    return static_cast<int>(i);
  };
  if (type_ == Type::Int) return {toInt(*this)};
  if (type_ != Type::List) throw error("expected a list of integers, got " + given(*this));
  std::vector<int> out;
  out.reserve(list_.size());
  for (const Value& item : list_) out.push_back(toInt(item));
  return out;
}

ConfigError Value::error(const std::string& message, const std::string& plugin) const {
  return ConfigError(Diagnostic{location_, path_, plugin, message});
}

ConfigError Value::errorAt(const std::string& key, const std::string& message,
                           const std::string& plugin) const {
  if (const Value* v = find(key)) {
    Diagnostic d{v->location_, v->path_, plugin, message};
    if (d.key_path.empty()) d.key_path = childPath(path_, key);
    if (d.location.line <= 0 && v->key_location_.line > 0) d.location = v->key_location_;
    if (d.location.line <= 0) d.location = location_;
    return ConfigError(std::move(d));
  }
  return ConfigError(Diagnostic{location_, childPath(path_, key), plugin, message});
}

std::string Value::formatReal(double x) {
  return formatRealText(x);
}

}  // namespace softafford
