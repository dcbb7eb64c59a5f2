// Value -> block YAML text that parses back to the same Value (config.resolved.yaml).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "yaml_value.hpp"

namespace softafford::core {
namespace {

bool isPlainSafeChar(char c, bool first) {
  const auto u = static_cast<unsigned char>(c);
  if (std::isalnum(u) || c == '_' || c == '.' || c == '/') return true;
  return !first && (c == '-' || c == '+' || c == ' ');
}

/// True if `s` can be written unquoted and still reads back as this exact string.
bool plainSafe(const std::string& s) {
  if (s.empty() || s.back() == ' ') return false;
  // "---" and "..." at the start of a line are document markers (a plain "... a" key would end
  // the document).
  if (s.rfind("---", 0) == 0 || s.rfind("...", 0) == 0) return false;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!isPlainSafeChar(s[i], i == 0)) return false;
  try {
    return resolvePlainScalar(s, {}).isString();
  } catch (const ConfigError&) {
    return false;  // e.g. a string of digits too long for an integer: quote it
  }
}

/// A code point that a reader may take for a line break or a byte-order mark (U+0085, U+2028,
/// U+2029, U+FEFF): written as its \u escape.
struct SpecialCodePoint {
  const char* utf8;
  const char* escape;
};
constexpr SpecialCodePoint kSpecialCodePoints[] = {{"\xc2\x85", "\\u0085"},
                                                   {"\xe2\x80\xa8", "\\u2028"},
                                                   {"\xe2\x80\xa9", "\\u2029"},
                                                   {"\xef\xbb\xbf", "\\ufeff"}};

/// The special code point starting at s[i], if any.
const SpecialCodePoint* specialCodePointAt(const std::string& s, std::size_t i) {
  for (const SpecialCodePoint& special : kSpecialCodePoints)
    if (s.compare(i, std::strlen(special.utf8), special.utf8) == 0) return &special;
  return nullptr;
}

std::string quotedText(const std::string& s) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const auto u = static_cast<unsigned char>(c);
    if (const SpecialCodePoint* special = specialCodePointAt(s, i)) {
      out += special->escape;
      i += std::strlen(special->utf8) - 1;
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;  // UTF-8 passes through
    }
  }
  return out + "\"";
}

std::string stringText(const std::string& s) {
  return plainSafe(s) ? s : quotedText(s);
}

bool isScalar(const Value& v) {
  return !v.isList() && !v.isMap();
}

/// Written on one line: scalars, empty containers, and lists of scalars (`[1.0, 2.0]`).
bool isInline(const Value& v) {
  if (isScalar(v)) return true;
  if (v.isMap()) return v.asMap().empty();
  for (const Value& item : v.asList())
    if (!isScalar(item)) return false;
  return true;
}

std::string inlineText(const Value& v) {
  switch (v.type()) {
    case Value::Type::Null:
      return "null";
    case Value::Type::Bool:
      return v.asBool() ? "true" : "false";
    case Value::Type::Int:
      return std::to_string(v.asInt());
    case Value::Type::Real:
      return Value::formatReal(v.asReal());
    case Value::Type::String:
      return stringText(v.asString());
    case Value::Type::Map:
      return "{}";
    case Value::Type::List: {
      std::string out = "[";
      for (std::size_t i = 0; i < v.asList().size(); ++i)
        out += (i > 0 ? ", " : "") + inlineText(v.asList()[i]);
      return out + "]";
    }
  }
  return "null";
}

/// Writes a non-inline map or list, every line indented by `indent` spaces.
void emitBlock(const Value& v, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (v.isMap()) {
    for (const auto& [key, child] : v.asMap()) {
      out += pad + stringText(key) + ":";
      if (isInline(child)) {
        out += " " + inlineText(child) + "\n";
      } else {
        out += "\n";
        emitBlock(child, indent + 2, out);
      }
    }
    return;
  }
  for (const Value& item : v.asList()) {
    if (isInline(item)) {
      out += pad + "- " + inlineText(item) + "\n";
      continue;
    }
    // "- " takes the place of the item's own indentation on its first line.
    std::string nested;
    emitBlock(item, indent + 2, nested);
    out += pad + "- " + nested.substr(static_cast<std::size_t>(indent) + 2);
  }
}

}  // namespace

std::string toYaml(const Value& value) {
  if (isInline(value)) return inlineText(value) + "\n";
  std::string out;
  emitBlock(value, 0, out);
  return out;
}

}  // namespace softafford::core
