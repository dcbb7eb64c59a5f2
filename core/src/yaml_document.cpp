// One YAML document through yaml-cpp, at most two parser calls; user-facing yaml-cpp errors.
#include "yaml_document.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/parser.h>

#include <cstring>
#include <sstream>

#include <string>
#include "softafford/config_error.hpp"

namespace softafford::core {
namespace {

std::string nestingMessage() {
  return "lists and maps are nested more than " + std::to_string(kMaxYamlNesting) +
         " levels deep (the limit for a configuration)";
}

/// Thrown by TrailingProbe when the parser starts a document after the first one.
struct TrailingDocument {
  YAML::Mark mark;
};

/// Receives the events of whatever follows the first document: it stops at the first one.
class TrailingProbe : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { throw TrailingDocument{mark}; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

std::string trailingMessage(const std::string& text, const YAML::Mark& mark) {
  const std::size_t pos = mark.pos < 0 ? text.size() : static_cast<std::size_t>(mark.pos);
  if (pos < text.size() && text.compare(pos, 3, "---") == 0)
    return "a second YAML document starts here; a configuration file holds exactly one (remove "
           "the '---' separator or split the file)";
  const char c = pos < text.size() ? text[pos] : '\0';
  switch (c) {
    case ',':
      return "unexpected ',' (a comma separates items only inside [ ] or { })";
    case ']':
    case '}':
      return std::string("unexpected '") + c + "' without a matching '" + (c == ']' ? '[' : '{') +
             "'";
    default:
      break;
  }
  if (c > ' ' && c < 0x7f)
    return std::string("unexpected '") + c +
           "': it does not continue the YAML above (check the indentation)";
  return "unexpected text after the end of the YAML above (check the indentation)";
}

}  // namespace

std::string keyTooLongMessage(const std::string& key) {
  return "a key of " + std::to_string(key.size()) + " bytes ('" + abbreviate(key) +
         "'): keys are names of at most " + std::to_string(kMaxYamlKeyLength) + " bytes";
}

YamlNestingTooDeep::YamlNestingTooDeep(const YAML::Mark& mark)
    : YAML::ParserException(mark, nestingMessage()) {}

void parseOneDocument(const std::string& text, YAML::EventHandler& handler) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  if (!parser.HandleNextDocument(handler)) return;
  TrailingProbe probe;
  try {
    parser.HandleNextDocument(probe);
  } catch (const TrailingDocument& trailing) {
    throw YamlTrailingContent(trailing.mark, trailingMessage(text, trailing.mark));
  }
}

std::string undefinedAliasMessage(const std::string& text, std::size_t pos) {
  std::string name;
  if (pos < text.size() && text[pos] == '*') {
    for (std::size_t i = pos + 1; i < text.size() && name.size() < 60; ++i) {
      const char c = text[i];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || std::strchr(",[]{}", c)) break;
      name += c;
    }
  }
  if (name.empty()) name = "...";
  return "undefined alias '*" + name + "' (an alias must follow the complete value anchored as '&" +
         name + "', and cannot be used inside it)";
}

std::string yamlErrorMessage(const YAML::Exception& e, const std::string& text) {
  if (dynamic_cast<const YamlNestingTooDeep*>(&e) != nullptr ||
      dynamic_cast<const YAML::DeepRecursion*>(&e) != nullptr)
    return nestingMessage();
  if (dynamic_cast<const YamlTrailingContent*>(&e) != nullptr) return e.msg;
  if (e.msg == YAML::ErrorMsg::UNKNOWN_ANCHOR && e.mark.pos >= 0)
    return undefinedAliasMessage(text, static_cast<std::size_t>(e.mark.pos));
  return "invalid YAML: " + e.msg;
}

}  // namespace softafford::core
