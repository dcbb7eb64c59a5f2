// Parsing YAML into Value trees: text checks, yaml-cpp events -> Value, plain-scalar typing.
#include "yaml_value.hpp"

#include "yaml_document.hpp"
#include "yaml_escapes.hpp"
#include "yaml_syntax_only.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace softafford::core {
namespace {

/// Upper bound on the values that aliases may copy into one document, so that recursive alias
/// expansion ("billion laughs") fails with a message instead of exhausting memory. Values
/// written out in the file are bounded by its size and not limited.
constexpr std::size_t kMaxAliasedValues = 100'000;

ConfigError errorAt(const SourceLocation& loc, const std::string& message) {
  return ConfigError(Diagnostic{loc, "", "", message});
}

std::string hexByte(unsigned char c) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", c);
  return text;
}

std::string codePoint(std::uint32_t cp) {
  char text[16];
  std::snprintf(text, sizeof text, "U+%04X", cp);
  return text;
}

/// Rejects what is not YAML text: NUL bytes, invalid UTF-8, and characters outside YAML's
/// printable set (c-printable: tab, LF, CR, x20-x7E, x85, xA0-xD7FF, xE000-xFFFD, x10000+).
void checkText(const std::string& text, const std::string& source) {
  int line = 1, column = 1;
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t size = text.size();
  for (std::size_t i = 0; i < size;) {
    const SourceLocation here{source, line, column};
    const unsigned char c = bytes[i];
    if (c == 0) throw errorAt(here, "NUL byte: this looks like a binary file, not YAML text");
    if (c < 0x80) {
      if (c == '\n') {
        ++line;
        column = 1;
      } else {
        if (c < 0x20 && c != '\t' && c != '\r')
          throw errorAt(here, "control character " + hexByte(c) +
                                  " is not allowed in YAML (is this a binary file?)");
        if (c == 0x7f) throw errorAt(here, "control character 0x7f is not allowed in YAML");
        ++column;
      }
      ++i;
      continue;
    }
    int length = 0;
    std::uint32_t cp = 0;
    if (c >= 0xc2 && c <= 0xdf) {
      length = 2, cp = c & 0x1f;
    } else if (c >= 0xe0 && c <= 0xef) {
      length = 3, cp = c & 0x0f;
    } else if (c >= 0xf0 && c <= 0xf4) {
      length = 4, cp = c & 0x07;
    } else {
      throw errorAt(
          here, "invalid UTF-8 byte " + hexByte(c) + " (a configuration file must be UTF-8 text)");
    }
    if (i + length > size)
      throw errorAt(here, "truncated UTF-8 sequence (a configuration file must be UTF-8 text)");
    for (int k = 1; k < length; ++k) {
      const unsigned char next = bytes[i + k];
      if ((next & 0xc0) != 0x80)
        throw errorAt(here, "invalid UTF-8 sequence starting with byte " + hexByte(c) +
                                " (a configuration file must be UTF-8 text)");
      cp = (cp << 6) | (next & 0x3f);
    }
    const bool overlong = (length == 3 && cp < 0x800) || (length == 4 && cp < 0x10000);
    if (overlong || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
      throw errorAt(here, "invalid UTF-8 sequence starting with byte " + hexByte(c) +
                              " (a configuration file must be UTF-8 text)");
    const bool printable = cp == 0x85 || (cp >= 0xa0 && cp <= 0xd7ff) ||
                           (cp >= 0xe000 && cp <= 0xfffd) || cp >= 0x10000;
    if (!printable) throw errorAt(here, "character " + codePoint(cp) + " is not allowed in YAML");
    i += static_cast<std::size_t>(length);
    ++column;  // columns count characters
  }
}

bool isDigits(const std::string& s, std::size_t begin, std::size_t end) {
  if (begin >= end) return false;
  for (std::size_t i = begin; i < end; ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

/// [-+]? ( \.[0-9]+ | [0-9]+ ( \.[0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
bool looksLikeReal(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  const std::size_t exponent = s.find_first_of("eE", i);
  const std::size_t mantissa_end = exponent == std::string::npos ? s.size() : exponent;
  const std::size_t dot = s.find('.', i);
  bool mantissa_ok = false;
  if (dot == std::string::npos || dot >= mantissa_end) {
    mantissa_ok = isDigits(s, i, mantissa_end);
  } else {
    const bool before = isDigits(s, i, dot);
    const bool after = isDigits(s, dot + 1, mantissa_end);
    mantissa_ok = (before && (after || dot + 1 == mantissa_end)) || (dot == i && after);
  }
  if (!mantissa_ok) return false;
  if (exponent == std::string::npos) return true;
  std::size_t e = exponent + 1;
  if (e < s.size() && (s[e] == '-' || s[e] == '+')) ++e;
  return isDigits(s, e, s.size());
}

}  // namespace

Value resolvePlainScalar(const std::string& text, const SourceLocation& loc) {
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL")
    return Value::null(loc);
  if (text == "true" || text == "True" || text == "TRUE") return Value::boolean(true, loc);
  if (text == "false" || text == "False" || text == "FALSE") return Value::boolean(false, loc);
  const std::size_t sign = (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (isDigits(text, sign, text.size())) {
    std::int64_t i = 0;
    const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
    const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), i);
    if (ec != std::errc() || end != text.data() + text.size())
      throw errorAt(loc, "integer " + abbreviate(text) + " does not fit in 64 bits");
    return Value::integer(i, loc);
  }
  const std::string body = text.substr(sign);
  const double sign_factor = text[0] == '-' ? -1.0 : 1.0;
  if (body == ".inf" || body == ".Inf" || body == ".INF")
    return Value::real(sign_factor * std::numeric_limits<double>::infinity(), loc);
  if (sign == 0 && (text == ".nan" || text == ".NaN" || text == ".NAN"))
    return Value::real(std::numeric_limits<double>::quiet_NaN(), loc);
  if (looksLikeReal(text)) {
    errno = 0;
    const double x = std::strtod(text.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(x))
      throw errorAt(loc, "real number " + abbreviate(text) + " is out of range");
    return Value::real(x, loc);
  }
  return Value::string(text, loc);
}

namespace {

/// The key `<<` of YAML 1.1 merge keys (plain, not quoted).
constexpr const char* kMergeKey = "<<";
/// Frame::keys's entry index for the merge key, which has no entry of its own.
constexpr std::size_t kMergeEntry = static_cast<std::size_t>(-1);

/// Builds a Value tree from yaml-cpp parser events (one document), resolving aliases and
/// YAML 1.1 merge keys.
class ValueBuilder : public YAML::EventHandler {
 public:
  ValueBuilder(std::string source, const std::string& text)
      : source_(std::move(source)), text_(text) {}

  std::optional<Value>& root() { return root_; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (expectingKey()) throw errorAt(loc(mark), "empty key (every map entry needs a name)");
    SourceLocation where = loc(mark);
    // yaml-cpp places the null of `key:` (nothing after the colon) on the next token; the
    // value was written at its key.
    if (!stack_.empty() && stack_.back().value.isMap() && where.line != stack_.back().key.line)
      where = stack_.back().key;
    complete(Value::null(where), anchor, 1, 1);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto found = anchors_.find(anchor);
    if (found == anchors_.end())
      throw errorAt(loc(mark),
                    undefinedAliasMessage(text_, static_cast<std::size_t>(std::max(mark.pos, 0))));
    aliased_ += found->second.second;
    if (aliased_ > kMaxAliasedValues)
      throw errorAt(loc(mark), "aliases expand to more than " + std::to_string(kMaxAliasedValues) +
                                   " values (runaway alias expansion?)");
    Value copy = found->second.first;
    if (expectingKey()) {
      if (!copy.isString()) throw errorAt(loc(mark), "an alias used as a key must be a string");
      setKey(copy.asString(), loc(mark), false);
      return;
    }
    copy.setLocation(loc(mark));
    complete(std::move(copy), YAML::NullAnchor, found->second.second, found->second.second);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& parsed) override {
    const std::string text = repairYamlCppEscapes(parsed);
    if (expectingKey()) {
      if (anchor != YAML::NullAnchor)
        anchors_.insert_or_assign(anchor,
                                  std::make_pair(Value::string(text, loc(mark)), std::size_t{1}));
      setKey(text, loc(mark), tag == "?" && text == kMergeKey);
      return;
    }
    Value v;
    if (tag == "!" || tag == "tag:yaml.org,2002:str") {
      v = Value::string(text, loc(mark));  // quoted, block scalar or !!str
    } else {
      v = resolvePlainScalar(text, loc(mark));
      if (tag == "tag:yaml.org,2002:float" && v.isInt())
        v = Value::real(static_cast<double>(v.asInt()), loc(mark));
    }
    complete(std::move(v), anchor, 1, 1);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(Value::list({}, loc(mark)), mark, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(Value::map({}, loc(mark)), mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  /// A `<<` entry of a map: the maps to merge (earlier ones win), and where the entry was.
  struct Merge {
    std::size_t position = 0;  // index in the map's entries
    std::vector<Value> sources;
  };
  struct Frame {
    Value value;
    YAML::anchor_t anchor = YAML::NullAnchor;
    std::size_t count_at_start = 0;
    bool have_key = false;
    bool merge_key = false;  // the pending key is `<<`
    std::string key_text;
    SourceLocation key;
    std::unordered_map<std::string, std::size_t> keys;  // written key -> its entry (O(1) lookup)
    SourceLocation merge_at;                            // where `<<` was written
    std::optional<Merge> merge;
  };

  SourceLocation loc(const YAML::Mark& mark) const {
    if (mark.is_null()) return {source_, 0, 0};
    return {source_, mark.line + 1, mark.column + 1};
  }

  bool expectingKey() const {
    return !stack_.empty() && stack_.back().value.isMap() && !stack_.back().have_key;
  }

  void setKey(const std::string& key, const SourceLocation& where, bool merge) {
    if (key.size() > kMaxYamlKeyLength) throw errorAt(where, keyTooLongMessage(key));
    Frame& frame = stack_.back();
    // Entries are stored as their values complete; `<<` has none (kMergeEntry).
    const auto [existing, inserted] =
        frame.keys.emplace(key, merge ? kMergeEntry : frame.value.asMap().size());
    if (!inserted) {
      const SourceLocation& first =
          existing->second == kMergeEntry
              ? frame.merge_at
              : frame.value.asMap()[existing->second].second.keyLocation();
      throw errorAt(where,
                    "duplicate key '" + abbreviate(key) + "' (first given at " + first.str() + ")");
    }
    if (merge) frame.merge_at = where;
    frame.have_key = true;
    frame.merge_key = merge;
    frame.key_text = key;
    frame.key = where;
  }

  void open(Value container, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (expectingKey())
      throw errorAt(loc(mark), "a list or map cannot be used as a key; keys must be plain names");
    if (stack_.size() >= kMaxYamlNesting) throw YamlNestingTooDeep(mark);
    Frame frame;
    frame.value = std::move(container);
    frame.anchor = anchor;
    frame.count_at_start = count_;
    stack_.push_back(std::move(frame));
  }

  void close() {
    Frame frame = std::move(stack_.back());
    stack_.pop_back();
    if (frame.merge) applyMerge(frame);
    // The children are counted already; the container itself adds one.
    complete(std::move(frame.value), frame.anchor, count_ - frame.count_at_start + 1, 1);
  }

  /// Records the value of a `<<` key: a map, or a list of maps.
  void recordMerge(Frame& frame, Value v) {
    Merge merge;
    merge.position = frame.value.asMap().size();
    const std::string expected =
        "a merge key '<<' takes a map (usually an alias such as *defaults) or a list of maps, got ";
    if (v.isMap()) {
      merge.sources.push_back(std::move(v));
    } else if (v.isList()) {
      for (Value& item : v.asList()) {
        if (!item.isMap())
          throw errorAt(item.location(), expected + "a list holding " +
                                             Value::typeName(item.type()) + " " + item.describe());
        merge.sources.push_back(std::move(item));
      }
    } else {
      throw errorAt(v.location(),
                    expected + Value::typeName(v.type()) + (v.isNull() ? "" : " " + v.describe()));
    }
    frame.merge = std::move(merge);
    frame.have_key = false;
    frame.merge_key = false;
  }

  /// Inserts the merged entries where `<<` was written: keys written in the map win, then
  /// earlier maps of the list over later ones (YAML 1.1). Each entry keeps its locations.
  static void applyMerge(Frame& frame) {
    Merge& merge = *frame.merge;
    Value::MapEntries merged;
    std::unordered_set<std::string> taken;
    for (Value& source : merge.sources) {
      for (auto& [key, child] : source.asMap()) {
        if (frame.keys.count(key) != 0 || !taken.insert(key).second) continue;
        merged.emplace_back(key, std::move(child));
      }
    }
    auto& entries = frame.value.asMap();
    entries.insert(entries.begin() + static_cast<std::ptrdiff_t>(merge.position),
                   std::make_move_iterator(merged.begin()), std::make_move_iterator(merged.end()));
  }

  /// Stores a finished value in its parent. `size` counts the values it holds (what an alias
  /// to it would add), `added` what it adds to the document now.
  void complete(Value v, YAML::anchor_t anchor, std::size_t size, std::size_t added) {
    count_ += added;
    if (anchor != YAML::NullAnchor) anchors_.insert_or_assign(anchor, std::make_pair(v, size));
    if (stack_.empty()) {
      root_ = std::move(v);
      return;
    }
    Frame& parent = stack_.back();
    if (parent.value.isList()) {
      parent.value.asList().push_back(std::move(v));
      return;
    }
    if (parent.merge_key) {
      recordMerge(parent, std::move(v));
      return;
    }
    v.setKeyLocation(parent.key);
    parent.value.asMap().emplace_back(std::move(parent.key_text), std::move(v));
    parent.have_key = false;
  }

  std::string source_;
  const std::string& text_;
  std::vector<Frame> stack_;
  std::optional<Value> root_;
  std::map<YAML::anchor_t, std::pair<Value, std::size_t>> anchors_;
  std::size_t count_ = 0;    // values completed so far
  std::size_t aliased_ = 0;  // of which copied by aliases
};

SourceLocation markLocation(const YAML::Mark& mark, const std::string& source_name) {
  if (mark.is_null()) return {source_name, 0, 0};
  return {source_name, mark.line + 1, mark.column + 1};
}

ConfigError yamlError(const YAML::Exception& e, const std::string& text,
                      const std::string& source_name) {
  return errorAt(markLocation(e.mark, source_name), yamlErrorMessage(e, text));
}

/// Throws the ConfigError for yaml-cpp's syntax error if `text` is not valid YAML.
void throwIfSyntaxError(const std::string& text, const std::string& source_name) {
  try {
    YamlSyntaxOnly ignore;
    parseOneDocument(text, ignore);
  } catch (const YAML::Exception& e) {
    throw yamlError(e, text, source_name);
  }
}

}  // namespace

Value parseYamlString(const std::string& text, const std::string& source_name) {
  checkText(text, source_name);
  ValueBuilder builder(source_name, text);
  try {
    parseOneDocument(text, builder);
  } catch (const YAML::Exception& e) {
    throwIfSyntaxError(text, source_name);
    throw yamlError(e, text, source_name);
  } catch (const ConfigError&) {
    // yaml-cpp emits odd events before it notices some syntax errors (e.g. an unclosed '['),
    // which the builder may reject first: then the syntax error is the helpful message.
    throwIfSyntaxError(text, source_name);
    throw;
  }
  std::optional<Value>& root = builder.root();
  if (!root || root->isNull())
    throw errorAt({source_name, 1, 1},
                  "the configuration is empty (expected a map of settings, e.g. 'model: ...')");
  if (!root->isMap())
    throw errorAt(root->location(), "expected a map of settings at the top level, got " +
                                        std::string(Value::typeName(root->type())) + " " +
                                        root->describe());
  root->assignPaths("");
  return std::move(*root);
}

Value loadYamlFile(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw errorAt({path, 0, 0}, "cannot read configuration file: no such file");
  if (std::filesystem::is_directory(status))
    throw errorAt({path, 0, 0}, "cannot read configuration file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw errorAt({path, 0, 0},
                  std::string("cannot read configuration file: ") + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad())
    throw errorAt({path, 0, 0},
                  std::string("error while reading configuration file: ") + std::strerror(errno));
  return parseYamlString(content.str(), path);
}

}  // namespace softafford::core
