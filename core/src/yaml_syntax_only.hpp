// A yaml-cpp event handler that ignores every event: running the parser with it performs only
// yaml-cpp's own syntax checks (used to find the real syntax error behind odd events), with the
// same nesting limit as the loaders.
#pragma once

#include <yaml-cpp/eventhandler.h>

#include <cstddef>
#include <string>

#include "yaml_document.hpp"

namespace softafford::core {

class YamlSyntaxOnly : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    open(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void open(const YAML::Mark& mark) {
    if (++depth_ > kMaxYamlNesting) throw YamlNestingTooDeep(mark);
  }
  std::size_t depth_ = 0;
};

}  // namespace softafford::core
