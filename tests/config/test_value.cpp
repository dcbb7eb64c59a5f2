// softafford::Value: factories, typed access and its located errors, map operations, paths.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "softafford/value.hpp"

#include "config_error_of.hpp"

namespace softafford {
namespace {

SourceLocation at(int line, int column) {
  return {"model.yaml", line, column};
}

/// {model: {mesh: {spacing: "abc", size: [0.1, 2, 0.3]}, order: [1, 2.5]}} with locations.
Value sampleTree() {
  Value mesh = Value::map({}, at(2, 3));
  mesh.set("spacing", Value::string("abc", at(3, 14)));
  mesh.set("size", Value::list({Value::real(0.1, at(4, 12)), Value::integer(2, at(4, 17)),
                                Value::real(0.3, at(4, 20))},
                               at(4, 11)));
  Value model = Value::map({}, at(1, 1));
  model.set("mesh", mesh);
  model.set("order", Value::list({Value::integer(1, at(5, 11)), Value::real(2.5, at(5, 14))}));
  Value root = Value::map();
  root.set("model", model);
  root.assignPaths("");
  return root;
}

using config_test::errorOf;

TEST(Value, FactoriesAndTypes) {
  EXPECT_TRUE(Value().isNull());
  EXPECT_TRUE(Value::boolean(true).asBool());
  EXPECT_EQ(Value::integer(-7).asInt(), -7);
  EXPECT_DOUBLE_EQ(Value::real(2.5).asReal(), 2.5);
  EXPECT_DOUBLE_EQ(Value::integer(3).asReal(), 3.0);  // Int accepted as real
  EXPECT_EQ(Value::string("x").asString(), "x");
  EXPECT_EQ(Value::reals({1.0, 2.0}).asList().size(), 2u);
  EXPECT_TRUE(Value::integers({1, 2}).asList()[1].isInt());
  EXPECT_STREQ(Value::typeName(Value::Type::Int), "integer");
  EXPECT_STREQ(Value::typeName(Value::Type::Map), "map");
}

TEST(Value, DescribeIsShortAndTyped) {
  EXPECT_EQ(Value::string("abc").describe(), "\"abc\"");
  EXPECT_EQ(Value::integer(3).describe(), "3");
  EXPECT_EQ(Value::real(2.0).describe(), "2.0");  // stays recognisably real
  EXPECT_EQ(Value::real(0.1).describe(), "0.1");
  EXPECT_EQ(Value::reals({1.0, 2.5}).describe(), "[1.0, 2.5]");
  EXPECT_EQ(Value::map({{"a", Value::integer(1)}}).describe(), "{a: 1}");
  EXPECT_EQ(Value::null().describe(), "null");
  EXPECT_EQ(Value::real(std::numeric_limits<double>::infinity()).describe(), ".inf");
  std::vector<double> many(100, 1.5);
  const std::string long_text = Value::reals(many).describe();
  EXPECT_LT(long_text.size(), 80u);
  EXPECT_NE(long_text.find("..."), std::string::npos);
  std::string umlauts;
  for (int i = 0; i < 100; ++i) umlauts += "\xc3\xbc";  // "ü" x 100
  const std::string cut = Value::string(umlauts).describe();
  EXPECT_EQ(cut.substr(cut.size() - 6), "\xc3\xbc...\"");  // cut between characters
}

TEST(Value, AssignPathsUsesDotsAndZeroBasedIndices) {
  Value root = sampleTree();
  EXPECT_EQ(root.at("model").at("mesh").at("spacing").path(), "model.mesh.spacing");
  EXPECT_EQ(root.at("model").at("mesh").at("size").asList()[2].path(), "model.mesh.size[2]");
  Value list = Value::list({Value::map({{"c", Value::integer(1)}})});
  list.assignPaths("a.b");
  EXPECT_EQ(list.asList()[0].at("c").path(), "a.b[0].c");
}

TEST(Value, TypeMismatchIsAnchoredAtTheValueWithItsPath) {
  const Value root = sampleTree();
  const Value& mesh = root.at("model").at("mesh");
  EXPECT_EQ(errorOf([&] { mesh.getReal("spacing"); }),
            "model.yaml:3:14: error: model.mesh.spacing: expected a real number, got string "
            "\"abc\"");
  EXPECT_EQ(errorOf([&] { mesh.getInt("spacing"); }),
            "model.yaml:3:14: error: model.mesh.spacing: expected an integer, got string \"abc\"");
  EXPECT_EQ(errorOf([&] { mesh.getBool("spacing"); }),
            "model.yaml:3:14: error: model.mesh.spacing: expected true or false, got string "
            "\"abc\"");
  EXPECT_EQ(errorOf([&] { mesh.at("size").asString(); }),
            "model.yaml:4:11: error: model.mesh.size: expected a string, got list [0.1, 2, 0.3]");
  try {
    mesh.getReal("spacing");
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].location.line, 3);
    EXPECT_EQ(e.diagnostics()[0].location.column, 14);
    EXPECT_EQ(e.diagnostics()[0].key_path, "model.mesh.spacing");
  }
}

TEST(Value, MissingKeyIsAnchoredAtTheMap) {
  const Value root = sampleTree();
  EXPECT_EQ(errorOf([&] { root.at("model").at("mesh").at("spacingg"); }),
            "model.yaml:2:3: error: model.mesh.spacingg: missing key 'spacingg'");
  EXPECT_EQ(errorOf([&] { root.at("model").at("order").at("x"); }).substr(0, 40),
            "<unknown>: error: model.order: expected ");
}

TEST(Value, VectorsAndIntLists) {
  const Value root = sampleTree();
  const Vector size = root.at("model").at("mesh").getVector("size");
  ASSERT_EQ(size.size(), 3);
  EXPECT_DOUBLE_EQ(size[0], 0.1);
  EXPECT_DOUBLE_EQ(size[1], 2.0);
  EXPECT_DOUBLE_EQ(size[2], 0.3);
  EXPECT_EQ(Value::real(4.0).asVector().size(), 1);  // a number is a vector of one
  EXPECT_EQ(Value::integers({4, 5}).asIntList(), (std::vector<int>{4, 5}));
  EXPECT_EQ(Value::integer(9).asIntList(), (std::vector<int>{9}));
  EXPECT_EQ(errorOf([&] { root.at("model").getIntList("order"); }),
            "model.yaml:5:14: error: model.order[1]: expected an integer, got real 2.5");
  EXPECT_EQ(errorOf([] { Value::integer(std::int64_t{1} << 40).asIntList(); }),
            "<unknown>: error: integer 1099511627776 is out of range");
  EXPECT_EQ(errorOf([] { Value::string("x").asVector(); }),
            "<unknown>: error: expected a list of numbers, got string \"x\"");
}

TEST(Value, MapSetFindErase) {
  Value m;
  m.setPath("solver");
  m.set("a", Value::integer(1));  // null becomes a map
  m.set("b", Value::integer(2));
  m.set("a", Value::integer(3));  // replaces, keeps order
  ASSERT_TRUE(m.isMap());
  ASSERT_EQ(m.asMap().size(), 2u);
  EXPECT_EQ(m.asMap()[0].first, "a");
  EXPECT_EQ(m.getInt("a"), 3);
  EXPECT_EQ(m.at("b").path(), "solver.b");
  EXPECT_TRUE(m.has("b"));
  m.set("n", Value::null());
  EXPECT_NE(m.find("n"), nullptr);
  EXPECT_FALSE(m.has("n"));  // present but null
  m.erase("b");
  EXPECT_EQ(m.find("b"), nullptr);
  m.erase("never");  // no-op
  EXPECT_EQ(Value::integer(1).find("a"), nullptr);
  Value scalar = Value::integer(1);
  EXPECT_THROW(scalar.set("a", Value()), ConfigError);
}

TEST(Value, ErrorHelpersCarryPluginAndPaths) {
  Value root = sampleTree();
  const Value& mesh = root.at("model").at("mesh");
  const ConfigError e = mesh.at("spacing").error("must be positive", "pd_model");
  ASSERT_EQ(e.diagnostics().size(), 1u);
  EXPECT_EQ(e.diagnostics()[0].plugin, "pd_model");
  EXPECT_STREQ(e.what(), "model.yaml:3:14: error: model.mesh.spacing (pd_model): must be positive");
  EXPECT_EQ(std::string(mesh.errorAt("size", "too big", "pd_model").what()),
            "model.yaml:4:11: error: model.mesh.size (pd_model): too big");
  EXPECT_EQ(std::string(mesh.errorAt("absent", "needed here").what()),
            "model.yaml:2:3: error: model.mesh.absent: needed here");
}

TEST(Value, KeyLocationFallsBackToTheValue) {
  Value v = Value::integer(1, at(7, 9));
  EXPECT_EQ(v.keyLocation().line, 7);
  v.setKeyLocation(at(7, 3));
  EXPECT_EQ(v.keyLocation().column, 3);
  EXPECT_EQ(v.location().column, 9);
}

}  // namespace
}  // namespace softafford
