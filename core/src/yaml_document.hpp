// Running yaml-cpp over one YAML document with bounded work, and wording its errors for users.
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>

#include <cstddef>
#include <string>

namespace softafford::core {

/// Lists and maps nested deeper than this are an error (a pipeline needs fewer than ten
/// levels; yaml-cpp itself gives up at 500 with the message "bad file").
constexpr std::size_t kMaxYamlNesting = 100;

/// Keys longer than this are an error: keys are names, and YAML limits an implicit key to 1024
/// characters on its line (so a longer one could not be written back by toYaml).
constexpr std::size_t kMaxYamlKeyLength = 256;
/// "a key of N bytes ("abc..."): keys are names of at most 256 bytes".
std::string keyTooLongMessage(const std::string& key);

/// Thrown by event handlers when a list or map opens more than kMaxYamlNesting levels deep.
class YamlNestingTooDeep : public YAML::ParserException {
 public:
  explicit YamlNestingTooDeep(const YAML::Mark& mark);
};

/// Thrown by parseOneDocument for text after the one document (its message says what it is).
class YamlTrailingContent : public YAML::ParserException {
 public:
  using YAML::ParserException::ParserException;
};

/// Runs yaml-cpp over `text` into `handler` for exactly one document (none for empty text).
/// Anything after that document throws YamlTrailingContent at its mark: a second document
/// ('---'), or a stray ',' ']' '}' that yaml-cpp 0.7 would hand back as an endless series of
/// empty documents (jbeder/yaml-cpp#1040). yaml-cpp is called at most twice: no loop that
/// could fail to make progress.
void parseOneDocument(const std::string& text, YAML::EventHandler& handler);

/// The message for a yaml-cpp exception raised while parsing `text`: "invalid YAML: ..." for
/// syntax errors; the text after the document (YamlTrailingContent); the nesting limit for
/// YamlNestingTooDeep and yaml-cpp's own depth guard; the
/// alias by name (undefinedAliasMessage) for a reference to an anchor never defined.
std::string yamlErrorMessage(const YAML::Exception& e, const std::string& text);

/// The one message for an alias that names no complete anchored value: undefined, or used
/// inside the value it names. `text` is the parsed text, `pos` the offset of the '*'.
std::string undefinedAliasMessage(const std::string& text, std::size_t pos);

}  // namespace softafford::core
