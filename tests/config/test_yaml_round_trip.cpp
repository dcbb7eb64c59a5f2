// Property: whatever the loader accepts, toYaml writes a text that loads back to an equal tree
// (config.resolved.yaml is a file the tool itself reads). Checked on every file of the fuzz
// corpus, the regression cases and the shipped pipelines, and on generated trees whose
// strings are drawn from what YAML reserves (indicators, document markers, escapes,
// line-break code points, numbers and booleans written as strings).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "yaml_value.hpp"

#include "same_value.hpp"

namespace softafford::core {
namespace {

namespace fs = std::filesystem;
using config_test::sameValue;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// load(toYaml(x)) == x, and toYaml is a fixed point on its own output.
::testing::AssertionResult roundTrips(const Value& value) {
  const std::string emitted = toYaml(value);
  Value again;
  try {
    again = parseYamlString(emitted, "emitted.yaml");
  } catch (const ConfigError& e) {
    return ::testing::AssertionFailure() << "toYaml output does not load: " << e.what() << "\n"
                                         << emitted;
  }
  if (auto same = sameValue(value, again); !same) return same << "\n" << emitted;
  if (toYaml(again) != emitted) return ::testing::AssertionFailure() << "not stable:\n" << emitted;
  return ::testing::AssertionSuccess();
}

/// Every YAML file of the corpora that loads round-trips. Returns how many loaded.
int checkCorpus(const fs::path& directory) {
  int loaded = 0;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    if (!entry.is_regular_file() || entry.path().extension() == ".msh") continue;
    Value value;
    try {
      value = parseYamlString(readFile(entry.path()), entry.path().filename().string());
    } catch (const ConfigError&) {
      continue;  // rejected at a location: the fuzz target checks the message
    }
    ++loaded;
    EXPECT_TRUE(roundTrips(value)) << entry.path();
  }
  return loaded;
}

TEST(YamlRoundTrip, EveryCorpusFileThatLoads) {
  const fs::path source = SOFTAFFORD_SOURCE_DIR;
  // Counts as checked in (measured): a file that stops loading shows here.
  EXPECT_GE(checkCorpus(source / "tests/fuzz/corpus/yaml_loader"), 10);
  EXPECT_GE(checkCorpus(source / "tests/regression/cases"), 2);
  EXPECT_GE(checkCorpus(source / "configs"), 16);
}

/// The inputs fuzzing found whose toYaml did not load again (each also in the fuzz corpus).
TEST(YamlRoundTrip, FuzzFindings) {
  // yaml-cpp turns the escapes \_ and \N into the bytes 0xA0 and 0x85 (not UTF-8).
  const Value nbsp = parseYamlString("a: \"x\\_y\\Nz\"\n", "f.yaml");
  EXPECT_EQ(nbsp.at("a").asString(), "x\xc2\xa0y\xc2\x85z");
  EXPECT_TRUE(roundTrips(nbsp));
  // A key beginning with "..." is a document end marker when written plain.
  const Value dots = parseYamlString("\"... a\": 1\n\"--- b\": 2\n", "f.yaml");
  EXPECT_TRUE(roundTrips(dots));
  // A key holding a line break, echoed in a message, must not break the message's line.
  try {
    parseYamlString("- {\"k\\n\": 1}\n", "f.yaml");
    ADD_FAILURE() << "a list at the top level loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

/// Strings a plain scalar could be confused with, and characters YAML gives a meaning.
const std::vector<std::string>& trickyPieces() {
  static const std::vector<std::string> pieces = {"a",
                                                  "plugin",
                                                  "0",
                                                  "-1",
                                                  "1e3",
                                                  ".5",
                                                  "0x10",
                                                  "1_000",
                                                  "true",
                                                  "False",
                                                  "null",
                                                  "~",
                                                  "yes",
                                                  ".inf",
                                                  "-.inf",
                                                  ".nan",
                                                  "---",
                                                  "...",
                                                  "- ",
                                                  "? ",
                                                  ": ",
                                                  ":",
                                                  "#",
                                                  " #",
                                                  "&a",
                                                  "*a",
                                                  "!",
                                                  "!!str",
                                                  "%",
                                                  "@",
                                                  "`",
                                                  "|",
                                                  ">",
                                                  ">17",
                                                  "<<",
                                                  "[",
                                                  "]",
                                                  "{",
                                                  "}",
                                                  ",",
                                                  "'",
                                                  "\"",
                                                  "\\",
                                                  "\\_",
                                                  " ",
                                                  "  ",
                                                  "\t",
                                                  "\n",
                                                  "\r",
                                                  "\x01",
                                                  "\x7f",
                                                  "\xc2\x85",
                                                  "\xc2\xa0",
                                                  "\xe2\x80\xa8",
                                                  "\xe2\x80\xa9",
                                                  "\xef\xbb\xbf",
                                                  "\xc3\xa9",
                                                  "\xf0\x9f\x98\x80",
                                                  ""};
  return pieces;
}

class TreeGenerator {
 public:
  explicit TreeGenerator(unsigned seed) : random_(seed) {}

  std::string text() {
    std::string s;
    const int pieces = pick(4);
    for (int k = 0; k < pieces; ++k) s += trickyPieces()[pick(trickyPieces().size())];
    return s;
  }

  Value scalar() {
    switch (pick(7)) {
      case 0:
        return Value::null();
      case 1:
        return Value::boolean(pick(2) == 1);
      case 2: {
        const std::int64_t extremes[] = {0, -1, std::numeric_limits<std::int64_t>::min(),
                                         std::numeric_limits<std::int64_t>::max()};
        return Value::integer(pick(2) ? extremes[pick(4)] : static_cast<std::int64_t>(random_()));
      }
      case 3: {
        const double specials[] = {-0.0,
                                   5e-324,
                                   1e308,
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::quiet_NaN(),
                                   0.1,
                                   1e22};
        std::uniform_real_distribution<double> exponent(-300.0, 300.0);
        return Value::real(pick(2) ? specials[pick(8)] : std::pow(10.0, exponent(random_)));
      }
      default:
        return Value::string(text());
    }
  }

  Value tree(int depth) {
    if (depth == 0 || pick(3) == 0) return scalar();
    const int size = pick(4);
    if (pick(2) == 0) {
      std::vector<Value> items;
      for (int k = 0; k < size; ++k) items.push_back(tree(depth - 1));
      return Value::list(std::move(items));
    }
    return map(size, depth);
  }

  /// `top`: the keys of the document's root map start at column 0, where "--- " and "... "
  /// are document markers; they get such a start a quarter of the time.
  Value map(int size, int depth, bool top = false) {
    static const char* const line_starts[] = {"--- ", "... ", "---", "...", "- ", "? ", "# "};
    Value::MapEntries entries;
    for (int k = 0; k < size; ++k) {
      std::string key = top && pick(4) == 0 ? line_starts[pick(7)] : "";
      key += text() + std::to_string(k);  // distinct keys
      entries.emplace_back(std::move(key), tree(depth - 1));
    }
    return Value::map(std::move(entries));
  }

 private:
  int pick(std::size_t n) { return static_cast<int>(random_() % n); }
  std::mt19937 random_;
};

TEST(YamlRoundTrip, GeneratedTrees) {
  TreeGenerator generate(20261225);
  for (int k = 0; k < 3000; ++k) {
    const Value root = generate.map(1 + k % 5, 4, true);
    ASSERT_TRUE(roundTrips(root)) << "tree " << k;
  }
}

}  // namespace
}  // namespace softafford::core
