// `--set a.b[2].c=VALUE` overrides applied to a parsed configuration.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>

#include <cctype>
#include <sstream>
#include <unordered_set>

#include "yaml_document.hpp"
#include "yaml_syntax_only.hpp"
#include "yaml_value.hpp"

namespace softafford::core {
namespace {

/// One step of a key path: a map key, or a list index.
struct Segment {
  bool is_index = false;
  std::string key;
  std::size_t index = 0;
  int column = 0;  // 1-based offset in the assignment
};

bool isKeyChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

std::vector<Segment> parseKeyPath(const std::string& path, const SourceLocation& origin,
                                  const std::string& assignment) {
  auto fail = [&](std::size_t offset, const std::string& message) {
    SourceLocation where = origin;
    where.column = static_cast<int>(offset) + 1;
    return ConfigError(
        Diagnostic{where, "", "", message + " in --set '" + abbreviate(assignment) + "'"});
  };
  std::vector<Segment> segments;
  std::size_t i = 0;
  while (i < path.size() || segments.empty()) {
    if (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (segments.empty()) throw fail(i, "expected a key before '['");
      if (close == std::string::npos) throw fail(i, "missing ']' after list index");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string::npos)
        throw fail(i + 1, "expected a list index (0, 1, 2, ...), got '" + abbreviate(digits) + "'");
      segments.push_back({true, {}, std::stoul(digits), static_cast<int>(i) + 2});
      i = close + 1;
    } else {
      if (!segments.empty()) {
        if (path[i] != '.')
          throw fail(i, std::string("expected '.' or '[' after '") +
                            (segments.back().is_index ? "]" : abbreviate(segments.back().key)) +
                            "'");
        ++i;
      }
      const std::size_t start = i;
      while (i < path.size() && isKeyChar(path[i])) ++i;
      if (i == start) {
        if (i < path.size() && path[i] != '.' && path[i] != '[')
          throw fail(i, "invalid character '" + abbreviate(std::string(1, path[i])) +
                            "' in key (keys use letters, digits, '_' and '-')");
        throw fail(i, "empty key");
      }
      if (i - start > kMaxYamlKeyLength)
        throw fail(start, keyTooLongMessage(path.substr(start, i - start)));
      segments.push_back({false, path.substr(start, i - start), 0, static_cast<int>(start) + 1});
    }
  }
  return segments;
}

/// Offset of `mark` in a --set value: its column on the first line; on a later line (a value
/// with line breaks) its offset in the text, so that the column still counts characters of
/// the argument.
int offset(const YAML::Mark& mark) {
  if (mark.is_null()) return 0;
  return mark.line == 0 ? mark.column : mark.pos;
}

/// Collects the one value of a YAML flow text, locating each part at the assignment's column.
class FlowValueBuilder : public YAML::EventHandler {
 public:
  FlowValueBuilder(SourceLocation origin, int value_column)
      : origin_(std::move(origin)), value_column_(value_column) {}
  Value result() { return values_.empty() ? Value::null(at(YAML::Mark())) : values_.front(); }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { add(Value::null(at(mark))); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw ConfigError(Diagnostic{at(mark), "", "", "aliases are not supported in --set values"});
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                const std::string& text) override {
    if (expectingKey()) {
      if (text.size() > kMaxYamlKeyLength)
        throw ConfigError(Diagnostic{at(mark), "", "", keyTooLongMessage(text)});
      keys_.push_back({text, at(mark)});
      stack_.back().have_key = true;
      return;
    }
    add(tag == "!" || tag == "tag:yaml.org,2002:str" ? Value::string(text, at(mark))
                                                     : resolvePlainScalar(text, at(mark)));
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(Value::list({}, at(mark)), mark);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    open(Value::map({}, at(mark)), mark);
  }
  void OnMapEnd() override { close(); }

 private:
  SourceLocation at(const YAML::Mark& mark) const {
    SourceLocation where = origin_;
    where.column = value_column_ + offset(mark);
    return where;
  }
  bool expectingKey() const {
    return !stack_.empty() && stack_.back().container.isMap() && !stack_.back().have_key;
  }
  void open(Value container, const YAML::Mark& mark) {
    if (expectingKey())
      throw ConfigError(Diagnostic{at(mark), "", "", "a list or map cannot be used as a key"});
    if (stack_.size() >= kMaxYamlNesting) throw YamlNestingTooDeep(mark);
    stack_.push_back(Level{std::move(container), false, {}});
  }
  void close() {
    Value done = std::move(stack_.back().container);
    stack_.pop_back();
    add(std::move(done));
  }
  void add(Value v) {
    if (stack_.empty()) {
      values_.push_back(std::move(v));
      return;
    }
    Level& parent = stack_.back();
    if (parent.container.isList()) {
      parent.container.asList().push_back(std::move(v));
      return;
    }
    if (!parent.have_key)
      throw ConfigError(Diagnostic{v.location(), "", "", "empty key in --set value"});
    auto [key, key_location] = std::move(keys_.back());
    keys_.pop_back();
    if (!parent.keys.insert(key).second)
      throw ConfigError(
          Diagnostic{key_location, "", "", "duplicate key '" + abbreviate(key) + "'"});
    v.setKeyLocation(key_location);
    parent.container.asMap().emplace_back(std::move(key), std::move(v));
    parent.have_key = false;
  }

  /// An open list or map.
  struct Level {
    Value container;
    bool have_key = false;                 // a map whose next key is read
    std::unordered_set<std::string> keys;  // a map's keys so far (duplicates in O(1))
  };

  SourceLocation origin_;
  int value_column_;
  std::vector<Level> stack_;
  std::vector<std::pair<std::string, SourceLocation>> keys_;
  std::vector<Value> values_;
};

ConfigError flowSyntaxError(const YAML::Exception& e, const std::string& text,
                            const SourceLocation& origin, int value_column,
                            const std::string& assignment) {
  std::string message = yamlErrorMessage(e, text);
  const std::string syntax = "invalid YAML: ";
  message =
      message.rfind(syntax, 0) == 0 ? " as YAML: " + message.substr(syntax.size()) : ": " + message;
  SourceLocation where = origin;
  where.column = value_column + offset(e.mark);
  return ConfigError(Diagnostic{
      where, "", "", "cannot parse the value of --set '" + abbreviate(assignment) + "'" + message});
}

Value parseFlowValue(const std::string& text, const SourceLocation& origin, int value_column,
                     const std::string& assignment) {
  FlowValueBuilder builder(origin, value_column);
  try {
    parseOneDocument(text, builder);
  } catch (const YAML::Exception& e) {
    YamlSyntaxOnly check;  // a syntax error before the builder's complaint comes first
    try {
      parseOneDocument(text, check);
    } catch (const YAML::Exception& syntax) {
      throw flowSyntaxError(syntax, text, origin, value_column, assignment);
    }
    throw flowSyntaxError(e, text, origin, value_column, assignment);
  } catch (const ConfigError&) {
    // yaml-cpp may emit odd events before it notices a syntax error (an unclosed '['), and
    // the builder may reject those first: report the syntax error if there is one.
    YamlSyntaxOnly check;
    try {
      parseOneDocument(text, check);
    } catch (const YAML::Exception& e) {
      throw flowSyntaxError(e, text, origin, value_column, assignment);
    }
    throw;
  }
  return builder.result();
}

}  // namespace

void applyOverride(Value& root, const std::string& assignment, int index) {
  const SourceLocation origin{"--set #" + std::to_string(index), 1, 1};
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos)
    throw ConfigError(Diagnostic{origin, "", "",
                                 "expected KEY=VALUE (e.g. model.youngs_modulus=2e4), got '" +
                                     abbreviate(assignment) + "'"});
  const std::vector<Segment> segments =
      parseKeyPath(assignment.substr(0, equals), origin, assignment);
  const int value_column = static_cast<int>(equals) + 2;
  Value value = parseFlowValue(assignment.substr(equals + 1), origin, value_column, assignment);

  Value* current = &root;
  std::string walked;  // the key path so far, for messages
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& segment = segments[s];
    SourceLocation where = origin;
    where.column = segment.column;
    const bool last = s + 1 == segments.size();
    if (segment.is_index) {
      if (!current->isList())
        throw ConfigError(Diagnostic{
            where, walked, "",
            "cannot index [" + std::to_string(segment.index) + "]: the value there is " +
                Value::typeName(current->type()) + " " + current->describe() + ", not a list"});
      auto& items = current->asList();
      if (segment.index >= items.size())
        throw ConfigError(Diagnostic{where, walked, "",
                                     "index " + std::to_string(segment.index) +
                                         " is out of range (the list has " +
                                         std::to_string(items.size()) + " entries)"});
      walked += "[" + std::to_string(segment.index) + "]";
      if (last) {
        value.setKeyLocation(where);
        items[segment.index] = std::move(value);
      } else {
        current = &items[segment.index];
      }
      continue;
    }
    if (current->isNull()) *current = Value::map({}, where);
    if (!current->isMap())
      throw ConfigError(Diagnostic{where, walked, "",
                                   "cannot select key '" + segment.key + "': the value there is " +
                                       Value::typeName(current->type()) + " " +
                                       current->describe() + ", not a map"});
    walked += (walked.empty() ? "" : ".") + segment.key;
    Value* child = current->find(segment.key);
    if (child == nullptr) {
      current->asMap().emplace_back(segment.key, Value::null(where));
      child = &current->asMap().back().second;
      child->setKeyLocation(where);
    }
    if (last) {
      value.setKeyLocation(child->keyLocation());
      *child = std::move(value);
    } else {
      current = child;
    }
  }
  root.assignPaths("");
}

}  // namespace softafford::core
