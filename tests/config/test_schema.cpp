// ParameterSchema::validate: every kind of problem, reported in one pass with exact positions;
// defaults, conversions, nested sections and plugins; ParameterSpec::summary.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_kind.hpp"
#include "yaml_value.hpp"

namespace softafford {
namespace {

std::shared_ptr<ParameterSchema> solverSchema() {
  auto solver = std::make_shared<ParameterSchema>();
  solver->real("tolerance").defaultValue(1e-6).greaterThan(0).doc("residual tolerance");
  solver->integer("max_iterations").defaultValue(50).min(1);
  return solver;
}

/// A schema shaped like a deformation model's.
ParameterSchema modelSchema() {
  ParameterSchema s;
  s.allowKey("plugin");
  s.real("youngs_modulus").unit("Pa").defaultValue(1e4).greaterThan(0).doc("Young's modulus E");
  s.real("poisson_ratio").defaultValue(0.45).min(0).lessThan(0.5);
  s.real("total_mass").unit("kg").optional().greaterThan(0);
  s.realVector("size", 2, 3).unit("m").required().doc("edge lengths");
  s.choice("mode", {"step", "static"}).defaultValue("static").doc("Jacobian mode");
  s.integer("iterations").defaultValue(10).min(1);
  s.path("mesh_file").optional();
  s.section("solver", solverSchema());
  s.intList("markers").optional().min(0);
  s.boolean("verbose").defaultValue(false);
  s.string("label").optional();
  s.any("extra").optional();
  return s;
}

/// Parses `yaml` (a document whose top level holds `model:`) and validates `model`.
struct Validated {
  Value root;
  std::vector<Diagnostic> out;
  const Value& model() const { return root.at("model"); }
  std::vector<std::string> messages() const {
    std::vector<std::string> text;
    for (const Diagnostic& d : out) text.push_back(d.str());
    return text;
  }
};

Validated validate(const std::string& yaml, const ParameterSchema& schema,
                   const std::string& base_dir = {}, const NestedPluginValidator& nested = {}) {
  Validated v{core::parseYamlString(yaml, "cfg.yaml"), {}};
  schema.validate(*v.root.find("model"), "pd", v.out, base_dir, nested);
  return v;
}

TEST(Schema, DefaultsAreFilledAndTyped) {
  const Validated v = validate("model:\n  plugin: pd\n  size: [1, 2]\n", modelSchema());
  ASSERT_TRUE(v.out.empty()) << v.messages()[0];
  const Value& m = v.model();
  EXPECT_TRUE(m.at("youngs_modulus").type() == Value::Type::Real);
  EXPECT_DOUBLE_EQ(m.getReal("youngs_modulus"), 1e4);
  EXPECT_EQ(m.at("youngs_modulus").location().line, 0);  // a default: no position
  EXPECT_EQ(m.at("youngs_modulus").path(), "model.youngs_modulus");
  EXPECT_EQ(m.getString("mode"), "static");
  EXPECT_EQ(m.getInt("iterations"), 10);
  EXPECT_FALSE(m.getBool("verbose"));
  EXPECT_FALSE(m.has("total_mass"));  // optional without default stays absent
  EXPECT_FALSE(m.has("label"));
  // An absent section is inserted with its own defaults.
  EXPECT_DOUBLE_EQ(m.at("solver").getReal("tolerance"), 1e-6);
  EXPECT_EQ(m.at("solver").at("max_iterations").path(), "model.solver.max_iterations");
  // Integers given for reals become reals, also inside vectors.
  EXPECT_TRUE(m.at("size").asList()[0].type() == Value::Type::Real);
  EXPECT_EQ(m.at("size").asList()[1].location().str(), "cfg.yaml:3:13");
}

TEST(Schema, ReportsEveryProblemInOnePass) {
  const Validated v = validate(
      "model:\n"
      "  plugin: pd\n"
      "  totalmass: 3\n"
      "  youngs_modulus: abc\n"
      "  poisson_ratio: 0.7\n"
      "  mode: stepp\n"
      "  iterations: 2.5\n"
      "  solver: {tolerance: -1, max_iteration: 3}\n"
      "  markers: [1, -2, x]\n"
      "  verbose: yes\n"
      "  label: 42\n",
      modelSchema());
  const std::vector<std::string> expected{
      "cfg.yaml:3:3: error: model.totalmass (pd): unknown key 'totalmass'; did you mean "
      "'total_mass'? (valid keys: youngs_modulus, poisson_ratio, total_mass, size, mode, "
      "iterations, mesh_file, solver, markers, verbose, label, extra)",
      "cfg.yaml:4:19: error: model.youngs_modulus (pd): expected a real number (Pa), got string "
      "\"abc\"",
      "cfg.yaml:5:18: error: model.poisson_ratio (pd): expected >= 0 and < 0.5, got 0.7",
      "cfg.yaml:1:1: error: model.size (pd): missing required key 'size' (real vector of 2 to "
      "3, m: edge lengths)",
      "cfg.yaml:6:9: error: model.mode (pd): expected one of step, static; got 'stepp' (did you "
      "mean 'step'?)",
      "cfg.yaml:7:15: error: model.iterations (pd): expected an integer, got real 2.5",
      "cfg.yaml:8:27: error: model.solver.max_iteration (pd): unknown key 'max_iteration'; did "
      "you mean 'max_iterations'? (valid keys: tolerance, max_iterations)",
      "cfg.yaml:8:23: error: model.solver.tolerance (pd): expected > 0, got -1",
      "cfg.yaml:9:16: error: model.markers[1] (pd): expected >= 0, got -2",
      "cfg.yaml:9:20: error: model.markers[2] (pd): expected an integer, got string \"x\"",
      "cfg.yaml:10:12: error: model.verbose (pd): expected true or false, got string \"yes\"",
      "cfg.yaml:11:10: error: model.label (pd): expected a string, got integer 42",
  };
  EXPECT_EQ(v.messages(), expected);
  for (const Diagnostic& d : v.out) EXPECT_EQ(d.plugin, "pd");
}

TEST(Schema, MissingRequiredKeyIsAnchoredAtTheSection) {
  const Validated v = validate("other: 1\nmodel:\n  plugin: pd\n", modelSchema());
  ASSERT_EQ(v.out.size(), 1u);
  EXPECT_EQ(v.out[0].location.str(), "cfg.yaml:2:1");  // where the section is named
  EXPECT_EQ(v.out[0].key_path, "model.size");
}

TEST(Schema, SectionThatIsNotAMap) {
  const Validated v = validate("model: [1, 2]\n", modelSchema());
  ASSERT_EQ(v.out.size(), 1u);
  EXPECT_EQ(v.out[0].str(),
            "cfg.yaml:1:8: error: model (pd): expected a map of parameters, got list [1, 2]");
  // An empty section (`model:` and nothing) is an empty map: only the required key is missing.
  const Validated blank = validate("model:\n", modelSchema());
  ASSERT_EQ(blank.out.size(), 1u);
  EXPECT_EQ(blank.out[0].key_path, "model.size");
  EXPECT_DOUBLE_EQ(blank.model().getReal("youngs_modulus"), 1e4);
}

TEST(Schema, BoundsAndVectorSizes) {
  ParameterSchema s;
  s.real("e").greaterThan(0);
  s.real("r").range(0, 1);
  s.realVector("v", 3, 3).unit("m").min(-1);
  s.realVector("w", 1, -1);
  s.integer("n").lessThan(5);
  const Validated v = validate("model: {e: -5, r: 1.5, v: [0, -2], n: 5, w: .nan}\n", s);
  const std::vector<std::string> expected{
      "cfg.yaml:1:12: error: model.e (pd): expected > 0, got -5",
      "cfg.yaml:1:19: error: model.r (pd): expected >= 0 and <= 1, got 1.5",
      "cfg.yaml:1:27: error: model.v (pd): expected 3 numbers, got 2",
      "cfg.yaml:1:45: error: model.w[0] (pd): expected a number, got real .nan",
      "cfg.yaml:1:39: error: model.n (pd): expected < 5, got 5",
  };
  EXPECT_EQ(v.messages(), expected);
  const Validated ok = validate("model: {e: 1, r: 0, v: [1, 2.5, -1], n: 4, w: 7}\n", s);
  EXPECT_TRUE(ok.out.empty());
  ASSERT_TRUE(ok.model().at("w").isList());  // a single number becomes a vector of one
  EXPECT_DOUBLE_EQ(ok.model().getVector("w")[0], 7.0);
  const Validated bad = validate("model: {v: [1, 2, -3]}\n", s);
  ASSERT_EQ(bad.out.size(), 1u);
  EXPECT_EQ(bad.out[0].str(), "cfg.yaml:1:19: error: model.v[2] (pd): expected >= -1, got -3");
  const Validated nan = validate("model: {e: .nan}\n", s);
  ASSERT_EQ(nan.out.size(), 1u);
  EXPECT_EQ(nan.out[0].message, "expected a real number, got real .nan");
}

// Reals are finite unless the key allows infinity (issue 16: `.inf` passed validation and
// the run failed later with NaN residuals).
TEST(Schema, RealsAreFiniteUnlessTheKeyAllowsInfinity) {
  ParameterSchema s = modelSchema();
  s.real("timeout").unit("s").optional().greaterThan(0).allowInfinite();
  s.realVector("limits", 1, 3).optional().allowInfinite();
  const Validated v = validate(
      "model:\n  youngs_modulus: .inf\n  size: [1, -.inf]\n  poisson_ratio: .nan\n"
      "  timeout: .inf\n  limits: [-.inf, 2, .inf]\n",
      s);
  const std::vector<std::string> expected{
      // in the schema's order
      "cfg.yaml:2:19: error: model.youngs_modulus (pd): expected a finite real number (Pa), "
      "got .inf",
      "cfg.yaml:4:18: error: model.poisson_ratio (pd): expected a real number, got real .nan",
      "cfg.yaml:3:13: error: model.size[1] (pd): expected a finite number (m), got -.inf"};
  EXPECT_EQ(v.messages(), expected);
  EXPECT_TRUE(std::isinf(v.model().getReal("timeout")));
  EXPECT_EQ(v.model().getVector("limits")[2], std::numeric_limits<double>::infinity());
}

TEST(Schema, NullForATypedKeyIsAnError) {
  const Validated v =
      validate("model:\n  size: [1, 2]\n  youngs_modulus:\n  label:\n", modelSchema());
  ASSERT_EQ(v.out.size(), 1u);
  EXPECT_EQ(
      v.out[0].str(),
      "cfg.yaml:3:3: error: model.youngs_modulus (pd): expected a real number (Pa), got null");
  EXPECT_FALSE(v.model().has("label"));  // optional: null means absent
}

TEST(Schema, PathsAreResolvedAgainstTheConfigFolder) {
  ParameterSchema s;
  s.path("mesh");
  s.path("absolute");
  s.path("out").defaultValue("results");
  const Validated v =
      validate("model: {mesh: ../meshes/liver.msh, absolute: /data/x.msh}\n", s, "/work/configs");
  ASSERT_TRUE(v.out.empty());
  EXPECT_EQ(v.model().getString("mesh"), "/work/meshes/liver.msh");
  EXPECT_EQ(v.model().at("mesh").location().str(), "cfg.yaml:1:15");
  EXPECT_EQ(v.model().getString("absolute"), "/data/x.msh");
  EXPECT_EQ(v.model().getString("out"), "results");  // defaults are not joined
  const Validated empty = validate("model: {mesh: ''}\n", s);
  ASSERT_EQ(empty.out.size(), 1u);
  EXPECT_EQ(empty.out[0].message, "expected a file path (non-empty string), got string \"\"");
}

TEST(Schema, SectionListsRecurseWithIndexedPaths) {
  auto stage = std::make_shared<ParameterSchema>();
  stage->real("duration").unit("s").required().greaterThan(0);
  stage->choice("phase", {"grasp", "retract"}).defaultValue("grasp");
  ParameterSchema s;
  s.sectionList("stages", stage);
  const Validated v = validate(
      "model:\n  stages:\n    - {duration: 1}\n    - {duration: 0, phse: retract}\n    - 3\n", s);
  const std::vector<std::string> expected{
      "cfg.yaml:4:21: error: model.stages[1].phse (pd): unknown key 'phse'; did you mean "
      "'phase'? (valid keys: duration, phase)",
      "cfg.yaml:4:18: error: model.stages[1].duration (pd): expected > 0, got 0",
      "cfg.yaml:5:7: error: model.stages[2] (pd): expected a map of parameters, got integer 3",
  };
  EXPECT_EQ(v.messages(), expected);
  EXPECT_EQ(v.model().at("stages").asList()[0].getString("phase"), "grasp");
  EXPECT_EQ(v.model().at("stages").asList()[0].at("phase").path(), "model.stages[0].phase");
}

TEST(Schema, PluginSectionsAreCheckedAndHandedToTheCore) {
  ParameterSchema s;
  s.plugin("controller", PluginKind::Controller).required();
  s.pluginList("features", PluginKind::FeatureDescriptor).defaultValue(Value::list());
  std::vector<std::string> seen;
  const NestedPluginValidator nested = [&](Value& section, PluginKind kind,
                                           std::vector<Diagnostic>& out) {
    seen.push_back(std::string(pluginKindName(kind)) + ":" + section.getString("plugin") + "@" +
                   section.path());
    if (section.has("gain"))
      out.push_back(Diagnostic{section.at("gain").location(), section.at("gain").path(),
                               section.getString("plugin"), "nested check"});
  };
  const Validated v = validate(
      "model:\n  controller: {plugin: mpc, gain: 2}\n  features:\n    - plugin: distance\n"
      "    - {markers: [1]}\n    - plugin: [x]\n    - angle\n",
      s, {}, nested);
  EXPECT_EQ(seen, (std::vector<std::string>{"controller:mpc@model.controller",
                                            "feature:distance@model.features[0]"}));
  const std::vector<std::string> expected{
      "cfg.yaml:2:35: error: model.controller.gain (mpc): nested check",
      "cfg.yaml:5:7: error: model.features[1].plugin (pd): missing required key 'plugin' (the "
      "name of the feature plugin to use)",
      "cfg.yaml:6:15: error: model.features[2].plugin (pd): expected a plugin name (string), got "
      "list [\"x\"]",
      "cfg.yaml:7:7: error: model.features[3] (pd): expected a feature plugin section {plugin: "
      "NAME, ...}, got string \"angle\"",
  };
  EXPECT_EQ(v.messages(), expected);
  const Validated missing = validate("model: {}\n", s);
  ASSERT_EQ(missing.out.size(), 1u);
  EXPECT_EQ(missing.out[0].message, "missing required key 'controller' (controller plugin)");
  EXPECT_TRUE(missing.model().at("features").asList().empty());
}

TEST(Schema, SummaryLine) {
  const ParameterSchema s = modelSchema();
  EXPECT_EQ(s.find("youngs_modulus")->summary(), "real, Pa, > 0, default 10000");
  EXPECT_EQ(s.find("poisson_ratio")->summary(), "real, >= 0 and < 0.5, default 0.45");
  EXPECT_EQ(s.find("size")->summary(), "real vector of 2 to 3, m, required");
  EXPECT_EQ(s.find("mode")->summary(), "one of step, static, default static");
  EXPECT_EQ(s.find("total_mass")->summary(), "real, kg, > 0, optional");
  EXPECT_EQ(s.find("solver")->summary(), "section, optional");
  ParameterSchema t;
  t.realVector("gravity", 3, 3).unit("m/s^2").defaultValue(std::vector<double>{0, 0, -9.81});
  t.pluginList("features", PluginKind::FeatureDescriptor).required();
  t.intList("nodes").defaultValue(std::vector<int>{1, 2});
  EXPECT_EQ(t.find("gravity")->summary(), "real vector of 3, m/s^2, default [0, 0, -9.81]");
  EXPECT_EQ(t.find("features")->summary(), "list of feature plugins, required");
  EXPECT_EQ(t.find("nodes")->summary(), "integer list, default [1, 2]");
  EXPECT_STREQ(parameterTypeName(ParameterType::NodeSet), "node set");
  EXPECT_STREQ(parameterTypeName(ParameterType::RealVector), "real vector");
}

TEST(Schema, DeclarationMistakesAreProgrammingErrors) {
  ParameterSchema s;
  s.real("x");
  EXPECT_THROW(s.real("x"), std::invalid_argument);
  EXPECT_THROW(s.realVector("v", 3, 2), std::invalid_argument);
}

TEST(Schema, MergeNeverLetsASameNameKeyWinSilently) {
  ParameterSchema s;
  s.real("gain").defaultValue(1.0);
  s.allowKey("plugin");
  ParameterSchema other;
  other.real("max_action_norm").defaultValue(2e-4);
  s.merge(other);
  ASSERT_NE(s.find("max_action_norm"), nullptr);
  ParameterSchema clash;
  clash.real("gain").defaultValue(5.0);
  clash.real("tolerance");
  EXPECT_THROW(s.merge(clash), std::invalid_argument);
  EXPECT_EQ(s.find("tolerance"), nullptr);  // unchanged
  ParameterSchema key_clash;
  key_clash.string("plugin");
  EXPECT_THROW(s.merge(key_clash), std::invalid_argument);
}

TEST(ClosestMatch, OnlySuggestsCloseWords) {
  const std::vector<std::string> keys{"total_mass", "youngs_modulus", "dt", "size"};
  EXPECT_EQ(closestMatch("totalmass", keys), "total_mass");
  EXPECT_EQ(closestMatch("Youngs_Modulus", keys), "youngs_modulus");
  EXPECT_EQ(closestMatch("youngs", keys), "youngs_modulus");  // a whole word of one key
  EXPECT_EQ(closestMatch("factor", {"target", "target_factor", "line_deviation"}), "target_factor");
  EXPECT_EQ(closestMatch("target", {"target_factor", "target_distance"}), "");  // ambiguous
  EXPECT_EQ(closestMatch("mass", keys), "total_mass");
  EXPECT_EQ(closestMatch("sise", keys), "size");
  EXPECT_EQ(closestMatch("dx", keys), "dt");
  EXPECT_EQ(closestMatch("qq", keys), "");
  EXPECT_EQ(closestMatch("", keys), "");
  EXPECT_EQ(closestMatch("anything", {}), "");
}

}  // namespace
}  // namespace softafford
