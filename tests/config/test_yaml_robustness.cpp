// YAML -> Value on hostile input: text yaml-cpp 0.7 loops on, deep nesting, huge scalars,
// undefined aliases, many keys; and YAML 1.1 merge keys with their locations.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "yaml_document.hpp"
#include "yaml_value.hpp"

#include "config_error_of.hpp"

namespace softafford::core {
namespace {

using config_test::errorOf;

std::string parseError(const std::string& text) {
  return errorOf([&] { parseYamlString(text, "cfg.yaml"); });
}

std::string setError(const std::string& assignment) {
  Value root = parseYamlString("a: 1\n", "cfg.yaml");
  return errorOf([&] { applyOverride(root, assignment, 3); });
}

// yaml-cpp 0.7 returns an endless series of empty documents for a stray ',' (issue 16).
TEST(YamlRobustness, StrayCommaEndsWithALocatedError) {
  EXPECT_EQ(parseError(","),
            "cfg.yaml:1:1: error: unexpected ',' (a comma separates items only inside [ ] or { })");
  EXPECT_EQ(parseError("- 1\n,"),
            "cfg.yaml:2:1: error: unexpected ',' (a comma separates items only inside [ ] or { })");
  EXPECT_EQ(parseError("a: 1\n---\n,\n"),
            "cfg.yaml:2:1: error: a second YAML document starts here; a configuration file holds "
            "exactly one (remove the '---' separator or split the file)");
  EXPECT_EQ(parseError("a: 1\n]\n"), "cfg.yaml:2:1: error: invalid YAML: illegal flow end");
  EXPECT_EQ(setError("a=,"),
            "--set #3:1:3: error: cannot parse the value of --set 'a=,': unexpected ',' (a comma "
            "separates items only inside [ ] or { })");
}

TEST(YamlRobustness, DeepNestingIsALocatedErrorAtTheLimit) {
  const auto nested = [](std::size_t depth) {
    return "a: " + std::string(depth, '[') + std::string(depth, ']') + "\n";
  };
  // The document's map is one level: kMaxYamlNesting - 1 lists still fit.
  EXPECT_NO_THROW(parseYamlString(nested(kMaxYamlNesting - 1), "cfg.yaml"));
  const std::string limit = "lists and maps are nested more than 100 levels deep";
  const std::string at_limit = parseError(nested(kMaxYamlNesting));
  EXPECT_EQ(at_limit.rfind("cfg.yaml:1:103: error: " + limit, 0), 0u) << at_limit;
  // Beyond yaml-cpp's own limit of 500 (which says "bad file"), and in block style too.
  EXPECT_EQ(parseError(nested(2000)).rfind("cfg.yaml:1:103: error: " + limit, 0), 0u);
  std::string block;
  for (int i = 0; i < 600; ++i) block += std::string(i, ' ') + "k" + std::to_string(i) + ":\n";
  EXPECT_EQ(parseError(block).rfind("cfg.yaml:101:", 0), 0u) << parseError(block);
  EXPECT_NE(parseError(block).find(limit), std::string::npos);
  const std::string unclosed = setError("a=" + std::string(600, '['));
  EXPECT_EQ(unclosed.rfind("--set #3:1:", 0), 0u) << unclosed;
  EXPECT_NE(unclosed.find(limit), std::string::npos) << unclosed;
}

TEST(YamlRobustness, HugeScalarsAreNotEchoedWhole) {
  const std::string digits(100000, '7');
  const std::string message = parseError("a: " + digits + "\n");
  EXPECT_EQ(message, "cfg.yaml:1:4: error: integer " + std::string(40, '7') +
                         "... (100000 bytes) does not fit in 64 bits");
  EXPECT_LT(setError("a=" + digits).size(), 300u);
  EXPECT_LT(parseError("a: 1\na: 2\n" + std::string(50000, 'k') + ": 1\n" +
                       std::string(50000, 'k') + ": 2\n")
                .size(),
            300u);
}

TEST(YamlRobustness, UndefinedAliasHasOneMessage) {
  const std::string tail =
      " (an alias must follow the complete value anchored as '&x', and "
      "cannot be used inside it)";
  // Never defined: yaml-cpp notices; used inside its own value: the loader notices.
  EXPECT_EQ(parseError("a: *x\n"), "cfg.yaml:1:4: error: undefined alias '*x'" + tail);
  EXPECT_EQ(parseError("a: &x [1, *x]\n"), "cfg.yaml:1:11: error: undefined alias '*x'" + tail);
}

TEST(YamlRobustness, HundredThousandKeysParse) {
  std::string text;
  const int keys = 100000;
  for (int i = 0; i < keys; ++i) text += "k" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  const Value root = parseYamlString(text, "cfg.yaml");
  ASSERT_EQ(root.asMap().size(), static_cast<std::size_t>(keys));
  EXPECT_EQ(root.asMap().back().second.asInt(), keys - 1);
  EXPECT_EQ(parseError(text + "k5: 1\n"),
            "cfg.yaml:100001:1: error: duplicate key 'k5' (first given at cfg.yaml:6:1)");
}

TEST(YamlMergeKeys, ASingleAliasMergesAndExplicitKeysWin) {
  const Value root = parseYamlString(
      "defaults: &model\n"
      "  plugin: pd\n"
      "  youngs_modulus: 1.0e4\n"
      "world: {model: {<<: *model, youngs_modulus: 1.2e4}}\n",
      "cfg.yaml");
  const Value& model = root.at("world").at("model");
  ASSERT_EQ(model.asMap().size(), 2u);
  EXPECT_EQ(model.asMap()[0].first, "plugin");  // merged entries sit where '<<' was
  EXPECT_EQ(model.getString("plugin"), "pd");
  EXPECT_EQ(model.getReal("youngs_modulus"), 1.2e4);
  // A merged value points at the text it came from, with the path where it landed.
  EXPECT_EQ(model.at("plugin").location().str(), "cfg.yaml:2:11");
  EXPECT_EQ(model.at("plugin").keyLocation().str(), "cfg.yaml:2:3");
  EXPECT_EQ(model.at("plugin").path(), "world.model.plugin");
  EXPECT_EQ(model.at("youngs_modulus").location().str(), "cfg.yaml:4:45");
}

TEST(YamlMergeKeys, AListOfAliasesMergesEarlierFirst) {
  const Value root = parseYamlString(
      "a: &a {x: 1, y: 2}\n"
      "b: &b {y: 3, z: 4}\n"
      "c:\n"
      "  w: 0\n"
      "  <<: [*a, *b, {z: 5, v: 6}]\n"
      "  x: 9\n",
      "cfg.yaml");
  const Value& c = root.at("c");
  std::string keys;
  for (const auto& [key, value] : c.asMap()) keys += key + "=" + value.describe() + " ";
  EXPECT_EQ(keys, "w=0 y=2 z=4 v=6 x=9 ");
  EXPECT_EQ(c.at("z").location().str(), "cfg.yaml:2:17");
  EXPECT_EQ(c.at("v").location().str(), "cfg.yaml:5:26");
}

TEST(YamlMergeKeys, NestedMergesAndQuotedKeys) {
  const Value root = parseYamlString(
      "base: &base {p: 1}\n"
      "mid: &mid {<<: *base, q: 2}\n"
      "top: {<<: *mid, r: 3}\n"
      "quoted: {\"<<\": 4}\n",
      "cfg.yaml");
  EXPECT_EQ(root.at("top").describe(), "{p: 1, q: 2, r: 3}");
  EXPECT_EQ(root.at("quoted").getInt("<<"), 4);  // a quoted '<<' is an ordinary key
}

TEST(YamlMergeKeys, WhatCannotBeMergedIsALocatedError) {
  const std::string expected =
      "error: a merge key '<<' takes a map (usually an alias such as *defaults) or a list of "
      "maps, got ";
  EXPECT_EQ(parseError("a: {<<: 3}\n"), "cfg.yaml:1:9: " + expected + "integer 3");
  EXPECT_EQ(parseError("a: {<<: [{x: 1}, 2]}\n"),
            "cfg.yaml:1:18: " + expected + "a list holding integer 2");
  EXPECT_EQ(parseError("a:\n  <<: {x: 1}\n  <<: {y: 1}\n"),
            "cfg.yaml:3:3: error: duplicate key '<<' (first given at cfg.yaml:2:3)");
  EXPECT_EQ(parseError("a:\n  x: 1\n  x: 2\n  <<: {y: 1}\n"),
            "cfg.yaml:3:3: error: duplicate key 'x' (first given at cfg.yaml:2:3)");
}

}  // namespace
}  // namespace softafford::core
