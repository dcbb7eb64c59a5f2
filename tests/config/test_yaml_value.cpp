// YAML -> Value: scalar typing, locations of values and keys, and every way a file can be bad.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>

#include "yaml_value.hpp"

#include "config_error_of.hpp"

namespace softafford::core {
namespace {

using config_test::errorOf;

std::string parseError(const std::string& text) {
  return errorOf([&] { parseYamlString(text, "cfg.yaml"); });
}

/// A file under the test's build folder, removed at the end of the test.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& content)
      : path_(std::string(SOFTAFFORD_TEST_TMP_DIR) + "/" + name) {
    std::ofstream out(path_, std::ios::binary);
    out << content;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(YamlValue, ScalarsAreTypedLikeYaml12) {
  const Value root = parseYamlString(
      "a: 3\nb: -4\nc: +5\nd: 2.5\ne: 1e-3\nf: .inf\ng: -.inf\nh: .nan\ni: true\nj: False\n"
      "k: ~\nl: null\nm:\nn: \"3\"\no: 'true'\np: abc\nq: 1.\nr: .5\ns: yes\nt: 0x1F\n"
      "u: !!str 12\nv: !!float 7\nw: 3 m\n",
      "cfg.yaml");
  EXPECT_EQ(root.at("a").asInt(), 3);
  EXPECT_EQ(root.at("b").asInt(), -4);
  EXPECT_EQ(root.at("c").asInt(), 5);
  EXPECT_TRUE(root.at("d").type() == Value::Type::Real);
  EXPECT_DOUBLE_EQ(root.at("d").asReal(), 2.5);
  EXPECT_DOUBLE_EQ(root.at("e").asReal(), 1e-3);
  EXPECT_TRUE(std::isinf(root.at("f").asReal()) && root.at("f").asReal() > 0);
  EXPECT_TRUE(std::isinf(root.at("g").asReal()) && root.at("g").asReal() < 0);
  EXPECT_TRUE(std::isnan(root.at("h").asReal()));
  EXPECT_TRUE(root.at("i").asBool());
  EXPECT_FALSE(root.at("j").asBool());
  EXPECT_TRUE(root.at("k").isNull());
  EXPECT_TRUE(root.at("l").isNull());
  EXPECT_TRUE(root.at("m").isNull());
  EXPECT_EQ(root.at("n").asString(), "3");
  EXPECT_EQ(root.at("o").asString(), "true");
  EXPECT_EQ(root.at("p").asString(), "abc");
  EXPECT_DOUBLE_EQ(root.at("q").asReal(), 1.0);
  EXPECT_TRUE(root.at("q").type() == Value::Type::Real);
  EXPECT_DOUBLE_EQ(root.at("r").asReal(), 0.5);
  EXPECT_EQ(root.at("s").asString(), "yes");  // YAML 1.2: not a bool
  EXPECT_EQ(root.at("t").asString(), "0x1F");
  EXPECT_EQ(root.at("u").asString(), "12");
  EXPECT_TRUE(root.at("v").type() == Value::Type::Real);
  EXPECT_EQ(root.at("w").asString(), "3 m");
}

TEST(YamlValue, EveryValueAndKeyIsLocatedAndPathed) {
  const Value root = parseYamlString(
      "model:\n  plugin: pd\n  mesh:\n    size: [0.1, 0.2]\nfeatures:\n  - plugin: distance\n"
      "    markers: [3, 4]\n  -   plugin: angle\n",
      "cfg.yaml");
  const Value& size = root.at("model").at("mesh").at("size");
  EXPECT_EQ(size.location().str(), "cfg.yaml:4:11");
  EXPECT_EQ(size.keyLocation().str(), "cfg.yaml:4:5");
  EXPECT_EQ(size.asList()[1].location().str(), "cfg.yaml:4:17");
  EXPECT_EQ(size.asList()[1].path(), "model.mesh.size[1]");
  const Value& second = root.at("features").asList()[1];
  EXPECT_EQ(second.at("plugin").location().str(), "cfg.yaml:8:15");
  EXPECT_EQ(second.at("plugin").path(), "features[1].plugin");
  EXPECT_EQ(root.at("features").asList()[0].at("markers").path(), "features[0].markers");
  // An empty value (`key:` and nothing) is located at its key, not at the next line.
  const Value blank = parseYamlString("a:\nb: 1\n", "cfg.yaml");
  EXPECT_EQ(blank.at("a").location().str(), "cfg.yaml:1:1");
  // The type error of a value names its file position and key path.
  EXPECT_EQ(errorOf([&] { root.at("model").at("plugin").asReal(); }),
            "cfg.yaml:2:11: error: model.plugin: expected a real number, got string \"pd\"");
}

TEST(YamlValue, AliasesAreCopied) {
  const Value root = parseYamlString("a: &p [1, 2]\nb: *p\n", "cfg.yaml");
  ASSERT_EQ(root.at("b").asList().size(), 2u);
  EXPECT_EQ(root.at("b").asList()[1].asInt(), 2);
  EXPECT_EQ(root.at("b").location().str(), "cfg.yaml:2:4");
  EXPECT_EQ(root.at("b").asList()[0].path(), "b[0]");
}

TEST(YamlValue, MalformedYamlReportsTheMark) {
  EXPECT_EQ(parseError("a: [1, 2\nb: 3\n"),
            "cfg.yaml:2:2: error: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(parseError("a: 1\n  b: 2\n"), "cfg.yaml:2:4: error: invalid YAML: illegal map value");
  EXPECT_EQ(parseError("a: b: c\n"), "cfg.yaml:1:5: error: invalid YAML: illegal map value");
  EXPECT_EQ(parseError("a: [1, 2]]\n"), "cfg.yaml:1:10: error: invalid YAML: illegal flow end");
}

TEST(YamlValue, StructuralProblems) {
  EXPECT_EQ(parseError("a: 1\nb: 2\na: 3\n"),
            "cfg.yaml:3:1: error: duplicate key 'a' (first given at cfg.yaml:1:1)");
  EXPECT_EQ(parseError("a: 1\n---\nb: 2\n"),
            "cfg.yaml:2:1: error: a second YAML document starts here; a configuration file "
            "holds exactly one (remove the '---' separator or split the file)");
  EXPECT_EQ(parseError("- 1\n- 2\n"),
            "cfg.yaml:1:1: error: expected a map of settings at the top level, got list [1, 2]");
  EXPECT_EQ(parseError("just text\n"),
            "cfg.yaml:1:1: error: expected a map of settings at the top level, got string "
            "\"just text\"");
  EXPECT_EQ(parseError("? [1, 2]\n: 3\n"),
            "cfg.yaml:1:3: error: a list or map cannot be used as a key; keys must be plain names");
  EXPECT_EQ(parseError("a: 99999999999999999999\n"),
            "cfg.yaml:1:4: error: integer 99999999999999999999 does not fit in 64 bits");
  EXPECT_EQ(parseError("a: 1e999\n"), "cfg.yaml:1:4: error: real number 1e999 is out of range");
}

TEST(YamlValue, EmptyDocuments) {
  const std::string expected =
      "cfg.yaml:1:1: error: the configuration is empty (expected a map of settings, e.g. "
      "'model: ...')";
  EXPECT_EQ(parseError(""), expected);
  EXPECT_EQ(parseError("# only a comment\n\n"), expected);
  EXPECT_EQ(parseError("---\n"), expected);
  EXPECT_EQ(parseError("~\n"), expected);
}

TEST(YamlValue, BinaryAndBadEncodingAreRejectedWithAPosition) {
  EXPECT_EQ(parseError(std::string("a: 1\nb: x\0y\n", 11)),
            "cfg.yaml:2:5: error: NUL byte: this looks like a binary file, not YAML text");
  EXPECT_EQ(parseError("a: 1\nb: \xff\n"),
            "cfg.yaml:2:4: error: invalid UTF-8 byte 0xff (a configuration file must be UTF-8 "
            "text)");
  EXPECT_EQ(parseError("a: \xc3(\n"),
            "cfg.yaml:1:4: error: invalid UTF-8 sequence starting with byte 0xc3 (a "
            "configuration file must be UTF-8 text)");
  EXPECT_EQ(parseError("a: \x01\n"),
            "cfg.yaml:1:4: error: control character 0x01 is not allowed in YAML (is this a "
            "binary file?)");
  // Valid UTF-8 is fine, and columns count characters.
  const Value ok = parseYamlString("name: \"Gewebe ü\"\nx: [ä, 2]\n", "cfg.yaml");
  EXPECT_EQ(ok.at("name").asString(), "Gewebe ü");
  EXPECT_EQ(ok.at("x").asList()[1].location().str(), "cfg.yaml:2:9");
}

TEST(YamlValue, RunawayAliasesFailInsteadOfExhaustingMemory) {
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char level = 'b'; level <= 'i'; ++level) {
    const char previous = static_cast<char>(level - 1);
    bomb += std::string(1, level) + ": &" + level + " [";
    for (int i = 0; i < 10; ++i) bomb += std::string(i ? ", *" : "*") + previous;
    bomb += "]\n";
  }
  const std::string message = parseError(bomb);
  EXPECT_NE(message.find("runaway alias expansion"), std::string::npos) << message;
}

TEST(YamlFile, MissingFileAndDirectory) {
  EXPECT_EQ(errorOf([] { loadYamlFile("/nonexistent/dir/pipeline.yaml"); }),
            "/nonexistent/dir/pipeline.yaml: error: cannot read configuration file: no such file");
  const std::string dir = SOFTAFFORD_TEST_TMP_DIR;
  EXPECT_EQ(errorOf([&] { loadYamlFile(dir); }),
            dir + ": error: cannot read configuration file: it is a directory");
}

TEST(YamlFile, EmptyFile) {
  const TempFile empty("empty_config.yaml", "");
  EXPECT_EQ(errorOf([&] { loadYamlFile(empty.path()); }),
            empty.path() +
                ":1:1: error: the configuration is empty (expected a map of settings, e.g. "
                "'model: ...')");
}

TEST(YamlFile, RandomBytesGiveAConfigErrorWithAPosition) {
  std::mt19937 rng(20261212);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 20; ++trial) {
    std::string content(4096, '\0');
    for (char& c : content) c = static_cast<char>(byte(rng));
    const TempFile garbage("random_bytes.yaml", content);
    try {
      loadYamlFile(garbage.path());
      ADD_FAILURE() << "random bytes parsed as a configuration";
    } catch (const ConfigError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u);
      EXPECT_EQ(e.diagnostics()[0].location.file, garbage.path());
      EXPECT_GE(e.diagnostics()[0].location.line, 1);
      EXPECT_GE(e.diagnostics()[0].location.column, 1);
    }
  }
}

TEST(YamlFile, LoadsAFileWithItsPathInLocations) {
  const TempFile file("good_config.yaml", "model:\n  youngs_modulus: 1e4\n");
  const Value root = loadYamlFile(file.path());
  EXPECT_DOUBLE_EQ(root.at("model").getReal("youngs_modulus"), 1e4);
  EXPECT_EQ(root.at("model").at("youngs_modulus").location().str(), file.path() + ":2:19");
}

}  // namespace
}  // namespace softafford::core
