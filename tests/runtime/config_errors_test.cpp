// Configuration errors through the CLI: exact FILE:LINE:COL and key path, exit status 2 for
// `validate` and `run` alike, never a crash.
#include <gtest/gtest.h>

#include <random>

#include "cli_runner.hpp"

namespace softafford {
namespace {

// A valid pipeline; tests replace one line to break it.
const char* const kValid =
    "name: errors\n"                        // 1
    "max_steps: 10\n"                       // 2
    "dt: 0.01\n"                            // 3
    "model:\n"                              // 4
    "  plugin: test_model\n"                // 5
    "  cells: 4\n"                          // 6
    "world:\n"                              // 7
    "  plugin: test_world\n"                // 8
    "contacts: [12, 14]\n"                  // 9
    "markers: [7, 17]\n"                    // 10
    "features:\n"                           // 11
    "  - plugin: test_feature\n"            // 12
    "    offset: [0.004, 0.0]\n"            // 13
    "controller:\n"                         // 14
    "  plugin: test_controller\n"           // 15
    "  use_model: true\n"                   // 16
    "stop: {loss_below: 1.0e-12}\n"         // 17
    "limits: {max_action_norm: 2.0e-4}\n";  // 18

std::string replaceLine(const std::string& text, int line, const std::string& replacement) {
  std::string out;
  int n = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    out += (n == line ? replacement : text.substr(start, end - start)) + "\n";
    start = end + 1;
    ++n;
  }
  return out;
}

struct Checked {
  test::CliResult validate, run;
  std::string file;
};

Checked check(const std::string& text, std::vector<std::string> extra = {}) {
  Checked c;
  c.file = test::freshDir("cfg") + "/pipeline.yaml";
  test::writeFile(c.file, text);
  std::vector<std::string> v = {"validate", c.file, "--plugin-path", TEST_PLUGIN_DIR};
  std::vector<std::string> r = {"run",           c.file,  "--plugin-path",
                                TEST_PLUGIN_DIR, "--out", test::freshDir("out")};
  v.insert(v.end(), extra.begin(), extra.end());
  r.insert(r.end(), extra.begin(), extra.end());
  c.validate = test::runCli(v);
  c.run = test::runCli(r);
  return c;
}

void expectError(const Checked& c, const std::string& where, const std::string& what) {
  for (const auto* result : {&c.validate, &c.run}) {
    EXPECT_EQ(result->status, 2) << result->err;
    EXPECT_NE(result->err.find(where), std::string::npos) << "want: " << where << "\n"
                                                          << result->err;
    EXPECT_NE(result->err.find(what), std::string::npos) << "want: " << what << "\n" << result->err;
  }
}

TEST(ConfigErrors, ValidPipelineValidates) {
  Checked c = check(kValid);
  EXPECT_EQ(c.validate.status, 0) << c.validate.err;
}

TEST(ConfigErrors, UnknownTopLevelKeyWithSuggestion) {
  Checked c = check(replaceLine(kValid, 2, "max_step: 10"));
  expectError(c, c.file + ":2:1: error: max_step (pipeline)", "did you mean 'max_steps'");
}

TEST(ConfigErrors, WrongTypeAtTheValue) {
  Checked c = check(replaceLine(kValid, 3, "dt: fast"));
  expectError(c, c.file + ":3:5: error: dt (pipeline)", "fast");
}

TEST(ConfigErrors, OutOfRange) {
  Checked c = check(replaceLine(kValid, 6, "  cells: 500"));
  expectError(c, c.file + ":6:10: error: model.cells (test_model)", "500");
}

TEST(ConfigErrors, UnknownPluginKeyWithSuggestion) {
  Checked c = check(replaceLine(kValid, 16, "  use_modle: true"));
  expectError(c, c.file + ":16:3: error: controller.use_modle (test_controller)",
              "did you mean 'use_model'");
}

TEST(ConfigErrors, UnknownPluginNameWithSuggestion) {
  Checked c = check(replaceLine(kValid, 15, "  plugin: test_controler"));
  expectError(c, c.file + ":15:11: error: controller.plugin", "did you mean 'test_controller'");
}

TEST(ConfigErrors, MissingRequiredKey) {
  const std::string text = replaceLine(replaceLine(replaceLine(kValid, 14, "#"), 15, "#"), 16, "#");
  Checked c = check(text);
  expectError(c, c.file + ":1:1: error:", "missing required key 'controller'");
}

TEST(ConfigErrors, EveryErrorReportedInOnePass) {
  std::string text = replaceLine(replaceLine(kValid, 2, "max_step: 10"), 3, "dt: -1");
  Checked c = check(text);
  expectError(c, c.file + ":2:1:", "max_step");
  expectError(c, c.file + ":3:5:", "dt");
  EXPECT_NE(c.validate.err.find("2 configuration errors"), std::string::npos) << c.validate.err;
}

TEST(ConfigErrors, ModelBasedControllerWithoutModel) {
  std::string text = replaceLine(replaceLine(kValid, 4, "#"), 5, "#");
  text = replaceLine(replaceLine(text, 6, "#"), 9, "contacts: [{position: [0.05, 0.05]}]");
  text = replaceLine(text, 10, "markers: [{position: [0.05, 0.075]}]");
  Checked c = check(text);
  expectError(c, c.file + ":15:11: error: controller.plugin", "needs a `model:`");
}

TEST(ConfigErrors, FeatureRejectsMarkerCountAtItsLine) {
  Checked c = check(replaceLine(kValid, 13, "    expect_markers: 3"));
  expectError(c, c.file + ":13:21: error: features[0].expect_markers (test_feature)", "3 markers");
}

TEST(ConfigErrors, MalformedYaml) {
  Checked c = check(replaceLine(kValid, 9, "contacts: [12, 14"));
  for (const auto* r : {&c.validate, &c.run}) {
    EXPECT_EQ(r->status, 2) << r->err;
    EXPECT_NE(r->err.find(c.file + ":"), std::string::npos) << r->err;
  }
}

TEST(ConfigErrors, EmptyMissingAndBinaryFiles) {
  Checked empty = check("");
  EXPECT_EQ(empty.validate.status, 2);
  EXPECT_EQ(empty.run.status, 2);
  EXPECT_NE(empty.validate.err.find(empty.file), std::string::npos) << empty.validate.err;

  auto missing = test::runCli({"validate", "/nonexistent/pipeline.yaml"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("/nonexistent/pipeline.yaml"), std::string::npos) << missing.err;
  auto missing_run = test::runCli({"run", "/nonexistent/pipeline.yaml"});
  EXPECT_EQ(missing_run.status, 2);

  std::mt19937 rng(7);
  std::string bytes(4096, '\0');
  for (auto& b : bytes) b = static_cast<char>(rng() & 0xff);
  Checked binary = check(bytes);
  EXPECT_EQ(binary.validate.status, 2) << binary.validate.err;
  EXPECT_EQ(binary.run.status, 2) << binary.run.err;
}

TEST(ConfigErrors, OverrideOfAnUnknownKeyPointsAtTheArgument) {
  Checked c = check(kValid, {"--set", "controller.gian=2"});
  expectError(c, "--set #1", "controller.gian");
  EXPECT_NE(c.validate.err.find("did you mean 'gain'"), std::string::npos) << c.validate.err;
}

TEST(ConfigErrors, OverrideValuesAreTypeChecked) {
  Checked c = check(kValid, {"--set", "max_steps=[1,2]"});
  expectError(c, "--set #1", "max_steps");
  Checked ok = check(kValid, {"--set", "contacts=[12, 13]", "--set", "max_steps=2"});
  EXPECT_EQ(ok.validate.status, 0) << ok.validate.err;
}

TEST(ConfigErrors, ContactErrorsNameTheListEntry) {
  // Were `<unknown>: error: contacts (pd): contact node 12 is listed twice`.
  Checked twice = check(kValid, {"--set", "contacts=[12,12]"});
  expectError(twice, "--set #1:1:14: error: contacts[1] (pipeline)",
              "contact node 12, as contacts[0] does: it is listed twice");
  Checked resolved = check(replaceLine(kValid, 9, "contacts: [12, {position: [0.05, 0.05]}]"));
  expectError(resolved, resolved.file + ":9:16: error: contacts[1] (pipeline)",
              "this contact resolves to node 12, as contacts[0] does: it is listed twice");
}

TEST(ConfigErrors, StopBoundsMustMatchTheFeatureComponents) {
  // test_feature has d*e = 4 components; 3 bounds are neither 1 nor 4. `validate` must say
  // so, not only `run` (the stop criteria are built with the pipeline).
  Checked c =
      check(replaceLine(kValid, 17, "stop: {feature_error_below: [1.0e-4, 1.0e-4, 1.0e-4]}"));
  expectError(c, c.file + ":17:29: error: stop.feature_error_below (pipeline)",
              "expected 1 bound (for every component) or 4 (one per feature component), got 3");
}

TEST(ConfigErrors, VectorLengthTiedToTheDimensionIsCheckedByTheCore) {
  // test_feature declares offset with lengthInDimensions() and checks nothing itself.
  Checked c = check(replaceLine(kValid, 13, "    offset: [0.004, 0.0, 0.0]"));
  expectError(c, c.file + ":13:13: error: features[0].offset (test_feature)",
              "expected d = 2 numbers (the pipeline is 2D), got 3");
}

TEST(ConfigErrors, ListElementKeysViaSetGetASuggestion) {
  Checked c = check(kValid, {"--set", "features[0].offst=[0.001, 0.0]"});
  expectError(c, "--set #1", "features[0].offst");
  EXPECT_NE(c.validate.err.find("did you mean 'offset'"), std::string::npos) << c.validate.err;
  Checked word = check(kValid, {"--set", "features[0].markers=3"});
  EXPECT_NE(word.validate.err.find("did you mean 'expect_markers'"), std::string::npos)
      << word.validate.err;
}

// Limits are the pipeline's (`limits:`, `actuator_contacts:`): each old spelling inside a
// plugin section says where its key went.
TEST(ConfigErrors, OldSpellingsOfTheLimitsSayWhereTheKeyWent) {
  const std::string moved = "` moved to the pipeline's `limits:` section (limits.";
  for (const std::string key : {"max_action_norm", "strain_limit", "max_speed"}) {
    const std::string value = key == "strain_limit" ? "{max: 1.4}" : "0.001";
    const Checked c = check(replaceLine(kValid, 16, "  " + key + ": " + value));
    expectError(c, c.file + ":16:3: error: controller." + key + " (test_controller)",
                "`" + key + moved + key + ")");
  }
  Checked world = check(replaceLine(kValid, 8, "  plugin: test_world\n  sensor_timeout: 0.5"));
  expectError(world, world.file + ":9:3: error: world.sensor_timeout (test_world)",
              "`sensor_timeout" + moved + "sensor_timeout)");
  // Reported once (not also as an unknown key), beside the section's other errors.
  EXPECT_EQ(world.validate.err.find("unknown key"), std::string::npos) << world.validate.err;
}

// A bench pipeline: a sensor, two actuators and their contacts.
const char* const kBench =
    "name: bench\n"                                                    // 1
    "max_steps: 3\n"                                                   // 2
    "stop: {loss_below: 1.0e-12}\n"                                    // 3
    "sensor:\n"                                                        // 4
    "  plugin: test_sensor\n"                                          // 5
    "actuators:\n"                                                     // 6
    "  - plugin: test_actuator\n"                                      // 7
    "  - plugin: test_actuator\n"                                      // 8
    "actuator_contacts: [[0], [1]]\n"                                  // 9
    "contacts: [{position: [0.0, 0.05]}, {position: [0.1, 0.05]}]\n"   // 10
    "markers: [{position: [0.05, 0.05]}, {position: [0.05, 0.08]}]\n"  // 11
    "features:\n"                                                      // 12
    "  - plugin: test_feature\n"                                       // 13
    "controller:\n"                                                    // 14
    "  plugin: test_controller\n"                                      // 15
    "limits: {max_action_norm: 0.0005}\n";                             // 16

TEST(ConfigErrors, OldSpellingsOfTheBenchKeysSayWhereTheKeyWent) {
  Checked ok = check(kBench);
  EXPECT_EQ(ok.validate.status, 0) << ok.validate.err;
  Checked sensor = check(replaceLine(kBench, 5, "  plugin: test_sensor\n  sensor_timeout: 2.0"));
  expectError(sensor, sensor.file + ":6:3: error: sensor.sensor_timeout (test_sensor)",
              "`sensor_timeout` moved to the pipeline's `limits:` section (limits.sensor_timeout)");
  Checked contacts = check(replaceLine(kBench, 7, "  - plugin: test_actuator\n    contacts: [0]"));
  expectError(contacts, contacts.file + ":8:5: error: actuators[0].contacts (test_actuator)",
              "`contacts` moved to the pipeline's `actuator_contacts:` (one list of contact "
              "indices per `actuators` entry, e.g. `actuator_contacts: [[0], [1]]`)");
}

TEST(ConfigErrors, APluginKeyThatShadowsACoreKeyIsAnError) {
  // `shadowing` declares max_speed in its schema: an error wherever it is named, even where
  // the pipeline does not write the key.
  Checked c = check(replaceLine(replaceLine(kValid, 15, "  plugin: shadowing"), 16, "#"),
                    {"--plugin-path", std::string(BAD_PLUGIN_DIR) + "/shadowing"});
  expectError(c, c.file + ":15:11: error: controller.plugin (shadowing)",
              "plugin 'shadowing' declares the key `max_speed`, which shadows the core's "
              "`limits.max_speed`");
}

TEST(ConfigErrors, TheLimitsNeedABoundOnTheMotion) {
  Checked none = check(replaceLine(kValid, 18, "limits: {sensor_timeout: 0.5}"));
  expectError(none, none.file + ":18:9: error: limits (pipeline)",
              "no bound on the contacts' motion: give max_action_norm (m per contact per step) "
              "or max_speed (m/s)");
  Checked absent = check(replaceLine(kValid, 18, "#"));
  expectError(absent, absent.file + ":1:1: error: limits (pipeline)", "no bound on the contacts'");
  Checked speed = check(replaceLine(kValid, 18, "limits: {max_speed: 0.05}"));
  EXPECT_EQ(speed.validate.status, 0) << speed.validate.err;
}

TEST(ConfigErrors, BadLimitValuesAreLocated) {
  auto expectAt = [](const std::string& limits, const std::string& where, const std::string& what) {
    const Checked c = check(replaceLine(kValid, 18, limits));
    expectError(c, c.file + ":18:" + where + " (pipeline)", what);
  };
  const std::string line = "limits: {max_action_norm: 2.0e-4, ";
  expectAt("limits: {max_action_norm: -1.0}", "27: error: limits.max_action_norm", "expected > 0");
  expectAt(line + "sensor_timeout: 0}", "51: error: limits.sensor_timeout", "expected > 0");
  expectAt(line + "strain_limit: {min: 2.0, max: 1.0}}", "49: error: limits.strain_limit",
           "expected min < max, got min 2.000000 and max 1.000000");
  expectAt(line + "strain_limit: {measure: volume}}", "59: error: limits.strain_limit.measure",
           "volume");
  expectAt(line + "max_sped: 0.02}", "35: error: limits.max_sped", "did you mean 'max_speed'");
  // max_speed * dt overflows: no usable bound per step.
  Checked huge =
      check(replaceLine(replaceLine(kValid, 18, "limits: {max_speed: 1.0e308}"), 3, "dt: 10.0"));
  expectError(huge, huge.file + ":18:21: error: limits.max_speed (pipeline)",
              "max_speed * dt = .inf m is not a usable bound per step; give max_action_norm");
}

TEST(ConfigErrors, TheActuatorContactMapIsChecked) {
  auto with = [](const std::string& map) { return replaceLine(kBench, 9, map); };
  Checked missing = check(with("#"));
  expectError(missing, missing.file + ":7:3: error: actuators (pipeline)",
              "2 actuators: say which contacts each drives with `actuator_contacts:`");
  struct Case {
    const char* map;
    const char* where;
    const char* what;
  };
  const Case cases[] = {
      {"actuator_contacts: [[0, 1]]", ":9:20: error: actuator_contacts (pipeline)",
       "expected one list of contact indices per actuators entry (2)"},
      {"actuator_contacts: [[0], [0]]", ":9:27: error: actuator_contacts[1][0] (pipeline)",
       "contact 0 is already driven by actuator 0"},
      {"actuator_contacts: [[0], [2]]", ":9:27: error: actuator_contacts[1][0] (pipeline)",
       "contact 2 does not exist (the pipeline has 2)"},
      {"actuator_contacts: [[0, 1], []]", ":9:29: error: actuator_contacts[1] (pipeline)",
       "expected the non-empty list of contact indices actuators[1] drives"},
      {"actuator_contacts: [[0], [one]]", ":9:27: error: actuator_contacts[1][0] (pipeline)",
       "expected a contact index (an integer >= 0)"},
  };
  for (const Case& c : cases) {
    Checked checked = check(with(c.map));
    expectError(checked, checked.file + c.where, c.what);
  }
  Checked unowned =
      check(kBench, {"--set",
                     "contacts=[{position: [0.0, 0.05]}, {position: [0.1, 0.05]}, {position: "
                     "[0.05, 0.0]}]"});
  expectError(unowned, unowned.file + ":9:20: error: actuator_contacts (pipeline)",
              "contact 2 has no actuator");
  // One actuator drives every contact without the map.
  Checked single = check(replaceLine(with("#"), 8, "#"));
  EXPECT_EQ(single.validate.status, 0) << single.validate.err;
  // A simulated world drives every contact itself.
  Checked world = check(kValid, {"--set", "actuator_contacts=[[0, 1]]"});
  expectError(world, "--set #1:1:19: error: actuator_contacts (pipeline)",
              "a simulated world drives every contact itself");
}

// The corpus of broken pipelines above, and the valid ones: `validate` and `run` reach the
// same verdict (exit 2 with the same diagnostics, or neither exits 2).
TEST(ConfigErrors, ValidateAndRunAgreeOnTheCorpus) {
  struct Case {
    std::string text;
    std::vector<std::string> extra;
    bool error;  // a configuration error (exit 2) expected
  };
  const std::string stop = "stop: {feature_error_below: ";
  std::vector<Case> corpus = {
      {kValid, {}, false},
      {replaceLine(kValid, 2, "max_step: 10"), {}, true},
      {replaceLine(kValid, 3, "dt: fast"), {}, true},
      {replaceLine(kValid, 6, "  cells: 500"), {}, true},
      {replaceLine(kValid, 16, "  use_modle: true"), {}, true},
      {replaceLine(kValid, 15, "  plugin: test_controler"), {}, true},
      {replaceLine(kValid, 13, "    expect_markers: 3"), {}, true},
      {replaceLine(kValid, 13, "    offset: [0.004, 0.0, 0.0]"), {}, true},
      {replaceLine(kValid, 17, stop + "[1.0e-4, 1.0e-4]}"), {}, true},
      {replaceLine(kValid, 17, stop + "[1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]}"), {}, false},
      {replaceLine(kValid, 17, stop + "[1.0e-4]}"), {}, false},
      {replaceLine(kValid, 17, "stop: {}"), {}, true},
      {replaceLine(kValid, 17, "stop: {fixed_duration: true}"), {}, false},
      {replaceLine(kValid, 17, "stop: {fixed_duration: true, loss_below: 1.0}"), {}, true},
      {replaceLine(kValid, 9, "contacts: [12, 14"), {}, true},
      {kValid, {"--set", "controller.gian=2"}, true},
      {kValid, {"--set", "max_steps=[1,2]"}, true},
      {kValid, {"--set", "features[0].offset=[1.0]"}, true},
      {kValid, {"--set", "features[0].factor=1.0"}, true},
  };
  for (const char* name : {"toy_model_based.yaml", "toy_model_free.yaml", "toy_bench.yaml"})
    corpus.push_back({test::readFile(std::string(TEST_CONFIG_DIR) + "/" + name), {}, false});
  for (const Case& c : corpus) {
    const Checked result = check(c.text, c.extra);
    SCOPED_TRACE(c.text.substr(0, 300) + (c.extra.empty() ? "" : " " + c.extra.back()));
    EXPECT_EQ(result.validate.status, c.error ? 2 : 0) << result.validate.err;
    EXPECT_EQ(result.run.status == 2, c.error)
        << "run " << result.run.status << ": " << result.run.err;
    if (c.error) {
      EXPECT_EQ(result.validate.err, result.run.err);
    }
  }
}

TEST(ConfigErrors, UsageErrorsExitTwo) {
  EXPECT_EQ(test::runCli({"run"}).status, 2);
  EXPECT_EQ(test::runCli({"run", "a.yaml", "--bogus"}).status, 2);
  EXPECT_EQ(test::runCli({"frobnicate"}).status, 2);
  auto help = test::runCli({"run", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--set"), std::string::npos);
  auto version = test::runCli({"--version"});
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.out.find("softafford 0."), std::string::npos);
}

}  // namespace
}  // namespace softafford
