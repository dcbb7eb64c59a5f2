// `--set` overrides and toYaml round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "softafford/parameter_schema.hpp"
#include "yaml_value.hpp"

#include "config_error_of.hpp"
#include "same_value.hpp"

namespace softafford::core {
namespace {

using config_test::errorOf;

Value sample() {
  return parseYamlString(
      "model:\n  plugin: pd\n  youngs_modulus: 1e4\n  mesh: {size: [0.1, 0.2]}\n"
      "features:\n  - plugin: distance\n    markers: [3, 4]\n  - plugin: angle\n",
      "cfg.yaml");
}

TEST(Override, ReplacesAScalarAndLocatesIt) {
  Value root = sample();
  applyOverride(root, "model.youngs_modulus=2e4", 1);
  const Value& e = root.at("model").at("youngs_modulus");
  EXPECT_DOUBLE_EQ(e.asReal(), 2e4);
  EXPECT_EQ(e.location().str(), "--set #1:1:22");
  EXPECT_EQ(e.keyLocation().str(), "cfg.yaml:3:3");  // the key was written in the file
  EXPECT_EQ(e.path(), "model.youngs_modulus");
}

TEST(Override, IndexesIntoListsAndParsesFlowValues) {
  Value root = sample();
  applyOverride(root, "features[1].markers=[77,118]", 2);
  const Value& markers = root.at("features").asList()[1].at("markers");
  ASSERT_EQ(markers.asIntList(), (std::vector<int>{77, 118}));
  EXPECT_EQ(markers.location().str(), "--set #2:1:21");
  EXPECT_EQ(markers.asList()[1].location().str(), "--set #2:1:25");
  EXPECT_EQ(markers.asList()[1].path(), "features[1].markers[1]");
  EXPECT_EQ(markers.keyLocation().str(), "--set #2:1:13");  // a new key: its segment

  applyOverride(root, "model.mesh.size[0]=0.5", 3);
  EXPECT_DOUBLE_EQ(root.at("model").at("mesh").at("size").asList()[0].asReal(), 0.5);
  applyOverride(root, "features[0].plugin=adaptive", 4);
  EXPECT_EQ(root.at("features").asList()[0].getString("plugin"), "adaptive");
  applyOverride(root, "model.name=\"3\"", 5);
  EXPECT_EQ(root.at("model").getString("name"), "3");
  applyOverride(root, "model.solver={tolerance: 1e-8, iterations: 20}", 6);
  EXPECT_EQ(root.at("model").at("solver").getInt("iterations"), 20);
  EXPECT_EQ(root.at("model").at("solver").at("iterations").location().str(), "--set #6:1:44");
  applyOverride(root, "model.empty=", 7);
  EXPECT_TRUE(root.at("model").at("empty").isNull());
}

TEST(Override, UnknownKeyIsCreatedAndThenReportedByValidation) {
  Value root = sample();
  applyOverride(root, "model.youngs_modulu=5", 1);
  ParameterSchema schema;
  schema.allowKey("plugin");
  schema.real("youngs_modulus").unit("Pa").greaterThan(0);
  schema.any("mesh");
  std::vector<Diagnostic> out;
  schema.validate(*root.find("model"), "pd", out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].str(),
            "--set #1:1:7: error: model.youngs_modulu (pd): unknown key 'youngs_modulu'; did you "
            "mean 'youngs_modulus'? (valid keys: youngs_modulus, mesh)");
}

TEST(Override, MalformedAssignments) {
  Value root = sample();
  EXPECT_EQ(errorOf([&] { applyOverride(root, "model.youngs_modulus", 1); }),
            "--set #1:1:1: error: expected KEY=VALUE (e.g. model.youngs_modulus=2e4), got "
            "'model.youngs_modulus'");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "=3", 2); }),
            "--set #2:1:1: error: empty key in --set '=3'");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "model..plugin=x", 3); }),
            "--set #3:1:7: error: empty key in --set 'model..plugin=x'");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "features[x].plugin=a", 4); }),
            "--set #4:1:10: error: expected a list index (0, 1, 2, ...), got 'x' in --set "
            "'features[x].plugin=a'");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "features[1.plugin=a", 5); }),
            "--set #5:1:9: error: missing ']' after list index in --set 'features[1.plugin=a'");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "features[5].plugin=a", 6); }),
            "--set #6:1:10: error: features: index 5 is out of range (the list has 2 entries)");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "model[0]=1", 7); }),
            "--set #7:1:7: error: model: cannot index [0]: the value there is map {plugin: "
            "\"pd\", youngs_modulus: 10000.0, mesh: {size: [0.1, 0.2]}}, not a list");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "model.youngs_modulus.x=1", 8); }),
            "--set #8:1:22: error: model.youngs_modulus: cannot select key 'x': the value there "
            "is real 10000.0, not a map");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "model.mesh=[1, 2", 9); }),
            "--set #9:1:12: error: cannot parse the value of --set 'model.mesh=[1, 2' as YAML: "
            "end of sequence flow not found");
  EXPECT_EQ(errorOf([&] { applyOverride(root, "model.my key=1", 10); }),
            "--set #10:1:9: error: expected '.' or '[' after 'my' in --set 'model.my key=1'");
  // Nothing was changed by the failed assignments.
  EXPECT_DOUBLE_EQ(root.at("model").getReal("youngs_modulus"), 1e4);
}

/// Deep equality including the exact bits of reals (NaN equals NaN, -0 differs from 0).
TEST(ToYaml, RoundTripsEveryKindOfValue) {
  const double inf = std::numeric_limits<double>::infinity();
  Value root = Value::map({
      {"reals", Value::reals({0.1, 1.0 / 3.0, 1e-300, 1e300, 5e-324, -0.0, 2.0, 1e22, -inf, inf,
                              std::numeric_limits<double>::quiet_NaN(), 123456789.125})},
      {"ints", Value::integers({0, -1, std::numeric_limits<std::int64_t>::min(),
                                std::numeric_limits<std::int64_t>::max()})},
      {"strings",
       Value::list({Value::string("plain"), Value::string("true"), Value::string("3"),
                    Value::string("1e5"), Value::string("a: b"), Value::string("#x"),
                    Value::string(""), Value::string(" lead"), Value::string("two\nlines"),
                    Value::string("say \"hi\"\\"), Value::string("Gewebe ü"), Value::string("~"),
                    Value::string("null"), Value::string("- x"), Value::string("[1]"),
                    Value::string("tab\there"), Value::string("99999999999999999999"),
                    Value::string(".inf"), Value::string("path/to/mesh.msh")})},
      {"flags", Value::list({Value::boolean(true), Value::boolean(false), Value::null()})},
      {"true", Value::string("key that needs quotes")},
      {"odd key: #1", Value::integer(1)},
      {"", Value::integer(2)},
      {"empty_map", Value::map()},
      {"empty_list", Value::list()},
      {"features",
       Value::list({Value::map({{"plugin", Value::string("distance")},
                                {"markers", Value::integers({3, 4})},
                                {"weights", Value::map({{"w", Value::real(0.5)}})}}),
                    Value::list({Value::list({Value::integer(1)}), Value::map()}), Value::map()})},
      {"nested", Value::map({{"deeper", Value::map({{"deepest", Value::reals({1.5})}})}})},
  });
  const std::string text = toYaml(root);
  Value back;
  ASSERT_NO_THROW(back = parseYamlString(text, "resolved.yaml")) << text;
  EXPECT_TRUE(config_test::sameValue(root, back)) << text;
  EXPECT_EQ(toYaml(back), text);  // stable
  EXPECT_NE(text.find("- plugin: distance\n    markers: [3, 4]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("[0.1, 0.3333333333333333, 1e-300,"), std::string::npos) << text;
}

TEST(ToYaml, ParsedFileRoundTrips) {
  const Value root = sample();
  const Value back = parseYamlString(toYaml(root), "again.yaml");
  EXPECT_TRUE(config_test::sameValue(root, back));
  EXPECT_EQ(toYaml(root),
            "model:\n  plugin: pd\n  youngs_modulus: 10000.0\n  mesh:\n    size: [0.1, 0.2]\n"
            "features:\n  - plugin: distance\n    markers: [3, 4]\n  - plugin: angle\n");
}

}  // namespace
}  // namespace softafford::core
