// Choice sections (core/src/choice_sections.hpp): a plugin section written as labelled
// alternatives and `use`, swapped in the file or with --set; every alternative validated,
// only the chosen one built; the resolved config and the summary say which ran.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"

namespace softafford {
namespace {

// The runtime tests' model-based toy pipeline with its controller as a choice.
const char* const kChoice =
    "name: choices\n"                                           // 1
    "max_steps: 400\n"                                          // 2
    "model: {plugin: test_model, cells: 4}\n"                   // 3
    "world: {plugin: test_world, cells: 4}\n"                   // 4
    "contacts: [12, 14]\n"                                      // 5
    "markers: [7, 17]\n"                                        // 6
    "features:\n"                                               // 7
    "  - use: near\n"                                           // 8
    "    near: {plugin: test_feature, offset: [0.004, 0.0]}\n"  // 9
    "    far: {plugin: test_feature, offset: [0.008, 0.0]}\n"   // 10
    "controller:\n"                                             // 11
    "  use: fast\n"                                             // 12
    "  fast:\n"                                                 // 13
    "    plugin: test_controller\n"                             // 14
    "    use_model: true\n"                                     // 15
    "    gain: 0.5\n"                                           // 16
    "  slow:\n"                                                 // 17
    "    plugin: test_controller\n"                             // 18
    "    use_model: true\n"                                     // 19
    "    gain: 0.1\n"                                           // 20
    "stop: {feature_error_below: [1.0e-5]}\n"                   // 21
    "limits: {max_action_norm: 0.001}\n";                       // 22

// The same pipeline written without choices, for `slow`.
const char* const kPlainSlow =
    "name: choices\n"
    "max_steps: 400\n"
    "model: {plugin: test_model, cells: 4}\n"
    "world: {plugin: test_world, cells: 4}\n"
    "contacts: [12, 14]\n"
    "markers: [7, 17]\n"
    "features:\n"
    "  - {plugin: test_feature, offset: [0.004, 0.0]}\n"
    "controller: {plugin: test_controller, use_model: true, gain: 0.1}\n"
    "stop: {feature_error_below: [1.0e-5]}\n"
    "limits: {max_action_norm: 0.001}\n";

std::string replaceLine(const std::string& text, int line, const std::string& replacement) {
  std::string out;
  int n = 1;
  for (std::size_t start = 0; start < text.size(); ++n) {
    const std::size_t end = text.find('\n', start);
    out += (n == line ? replacement : text.substr(start, end - start)) + "\n";
    start = end + 1;
  }
  return out;
}

struct Outcome {
  test::CliResult cli;
  std::string file, dir;
  YAML::Node summary;
};

Outcome runText(const std::string& text, std::vector<std::string> sets = {},
                const std::string& command = "run") {
  Outcome o;
  o.file = test::freshDir("choice") + "/pipeline.yaml";
  test::writeFile(o.file, text);
  o.dir = test::freshDir("choice_out");
  std::vector<std::string> args = {command, o.file, "--plugin-path", TEST_PLUGIN_DIR};
  if (command == "run") args.insert(args.end(), {"--out", o.dir});
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  o.cli = test::runCli(args);
  if (std::filesystem::exists(o.dir + "/summary.json"))
    o.summary = test::readJson(o.dir + "/summary.json");
  return o;
}

/// `validate` and `run` both exit 2 with `where` and `what` on stderr.
void expectError(const std::string& text, const std::vector<std::string>& sets,
                 const std::string& where_suffix, const std::string& what) {
  for (const char* command : {"validate", "run"}) {
    const Outcome o = runText(text, sets, command);
    EXPECT_EQ(o.cli.status, 2) << command << "\n" << o.cli.err;
    const std::string where = (where_suffix.rfind("--set", 0) == 0 ? "" : o.file) + where_suffix;
    EXPECT_NE(o.cli.err.find(where), std::string::npos) << "want: " << where << "\n" << o.cli.err;
    EXPECT_NE(o.cli.err.find(what), std::string::npos) << "want: " << what << "\n" << o.cli.err;
  }
}

TEST(ChoiceSections, OneSetSwapsTheControllerAndTheRunIsThePlainSections) {
  const Outcome fast = runText(kChoice);
  const Outcome slow = runText(kChoice, {"controller.use=slow"});
  const Outcome plain = runText(kPlainSlow);
  ASSERT_EQ(fast.cli.status, 0) << fast.cli.err;
  ASSERT_EQ(slow.cli.status, 0) << slow.cli.err;
  ASSERT_EQ(plain.cli.status, 0) << plain.cli.err;
  EXPECT_EQ(fast.summary["choices"]["controller"].as<std::string>(), "fast");
  EXPECT_EQ(slow.summary["choices"]["controller"].as<std::string>(), "slow");
  EXPECT_EQ(slow.summary["choices"]["features[0]"].as<std::string>(), "near");
  EXPECT_EQ(plain.summary["choices"].size(), 0u);
  EXPECT_EQ(slow.summary["plugins"]["controller"].as<std::string>(), "test_controller");
  // The chosen alternative runs exactly as the same section written plainly; the other gain
  // converges in fewer steps (measured 7 vs 41 steps).
  EXPECT_EQ(slow.summary["steps"].as<int>(), plain.summary["steps"].as<int>());
  EXPECT_EQ(slow.summary["final_loss"].as<double>(), plain.summary["final_loss"].as<double>());
  EXPECT_LT(fast.summary["steps"].as<int>(), slow.summary["steps"].as<int>());

  // config.resolved.yaml: the chosen alternative in place (a plain pipeline), the choice in a
  // header comment; it runs the same again.
  const std::string resolved = test::readFile(slow.dir + "/config.resolved.yaml");
  EXPECT_NE(resolved.find("# controller: use: slow (of the alternatives fast, slow)\n"),
            std::string::npos)
      << resolved;
  EXPECT_NE(resolved.find("# features[0]: use: near (of the alternatives near, far)\n"),
            std::string::npos);
  EXPECT_EQ(resolved.find("use:", resolved.find("\nname:")), std::string::npos) << resolved;
  const YAML::Node tree = YAML::Load(resolved);
  EXPECT_EQ(tree["controller"]["plugin"].as<std::string>(), "test_controller");
  EXPECT_DOUBLE_EQ(tree["controller"]["gain"].as<double>(), 0.1);
  const Outcome again = runText(resolved);
  ASSERT_EQ(again.cli.status, 0) << again.cli.err;
  EXPECT_EQ(again.summary["steps"].as<int>(), slow.summary["steps"].as<int>());
}

TEST(ChoiceSections, AFeatureEntryIsAChoiceToo) {
  const Outcome near = runText(kChoice);
  const Outcome far = runText(kChoice, {"features[0].use=far"});
  ASSERT_EQ(far.cli.status, 0) << far.cli.err;
  EXPECT_EQ(far.summary["choices"]["features[0]"].as<std::string>(), "far");
  // The target is the first marker moved by the chosen offset: 4 mm further for `far`.
  EXPECT_NEAR(
      far.summary["target_kappa"][0].as<double>() - near.summary["target_kappa"][0].as<double>(),
      0.004, 1e-12);
}

TEST(ChoiceSections, AnUnusedAlternativeIsValidatedAgainstItsSchema) {
  const std::string typo = replaceLine(kChoice, 20, "    gian: 0.1");
  expectError(typo, {}, ":20:5: error: controller.slow.gian (test_controller)",
              "did you mean 'gain'");
  // A key the core owns, in an unused alternative: where it went.
  expectError(replaceLine(kChoice, 20, "    max_speed: 0.1"), {},
              ":20:5: error: controller.slow.max_speed (test_controller)",
              "moved to the pipeline's `limits:` section");
  // The chosen one is validated as any section (reported once).
  const Outcome chosen = runText(replaceLine(kChoice, 16, "    gain: -1"), {}, "validate");
  EXPECT_EQ(chosen.cli.status, 2);
  EXPECT_NE(chosen.cli.err.find(chosen.file + ":16:11: error: controller.fast.gain"),
            std::string::npos)
      << chosen.cli.err;
  EXPECT_NE(chosen.cli.err.find("1 configuration error"), std::string::npos) << chosen.cli.err;
  // A valid file validates, with every alternative checked.
  EXPECT_EQ(runText(kChoice, {}, "validate").cli.status, 0);
}

TEST(ChoiceSections, AUseNamingNoAlternativeListsTheLabels) {
  expectError(kChoice, {"controller.use=adaptive"},
              "--set #1:1:16: error: controller.use (pipeline): `use: adaptive` names no "
              "alternative of this section; its alternatives are: fast, slow",
              "");
  expectError(replaceLine(kChoice, 12, "  use: slwo"), {},
              ":12:8: error: controller.use (pipeline)", "(did you mean 'slow'?)");
  // Reported once: not also as a section without `plugin:`.
  const Outcome o = runText(kChoice, {"controller.use=adaptive"}, "validate");
  EXPECT_EQ(o.cli.err.find("missing required key 'plugin'"), std::string::npos) << o.cli.err;
  EXPECT_NE(o.cli.err.find("1 configuration error"), std::string::npos) << o.cli.err;
  expectError(replaceLine(kChoice, 12, "  use: [fast]"), {},
              ":12:8: error: controller.use (pipeline)",
              "expected the label of one alternative (one of: fast, slow), got [\"fast\"]");
}

TEST(ChoiceSections, UseAndPluginTogetherAreAnError) {
  expectError(replaceLine(kChoice, 12, "  use: fast\n  plugin: test_controller"), {},
              ":13:11: error: controller.plugin (pipeline)",
              "a choice section picks one of its alternatives with `use`; it cannot also name a "
              "plugin (write `plugin:` inside each alternative, or drop `use`)");
  expectError(kChoice, {"controller.plugin=test_controller"},
              "--set #1:1:19: error: controller.plugin (pipeline): a choice section picks one "
              "of its alternatives with `use`; it cannot also name a plugin",
              "");
}

TEST(ChoiceSections, AParameterBesideTheAlternativesIsExplained) {
  expectError(kChoice, {"controller.gain=0.2"},
              "--set #1:1:17: error: controller.gain (pipeline): `gain` in a choice section is "
              "an alternative: expected a controller plugin section {plugin: NAME, ...}, got "
              "0.2 (a parameter of an alternative goes inside it: controller.LABEL.gain)",
              "");
}

}  // namespace
}  // namespace softafford
