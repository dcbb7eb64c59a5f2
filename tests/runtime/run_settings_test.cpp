// The run settings are typed when the pipeline is built (RunSettings): output, target_frames,
// the affordance radius and the stop criteria, so that the run loop reads no YAML.
#include "run_settings.hpp"

#include <gtest/gtest.h>

#include "pipeline.hpp"
#include "plugin_registry.hpp"
#include "run_logger.hpp"

namespace softafford::core {
namespace {

std::unique_ptr<Pipeline> toy(const std::vector<std::string>& overrides) {
  static RunLogger logger;
  static PluginRegistry registry({TEST_PLUGIN_DIR}, logger);
  return buildPipeline(loadPipelineConfig(std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml",
                                          overrides, registry),
                       registry);
}

TEST(RunSettings, DefaultsWhenTheKeysAreNotGiven) {
  const auto p = toy({});
  EXPECT_TRUE(p->run.output.log);
  EXPECT_EQ(p->run.output.frames_every, 0);
  EXPECT_EQ(p->run.target_frames, 1);
  // Without affordance.action_radius the radius is the action-norm limit (0.001 m here).
  EXPECT_EQ(p->run.affordance_radius, p->limits.max_action_norm);
  EXPECT_EQ(p->run.affordance_radius, 0.001);
  EXPECT_FALSE(p->run.stop.fixedDuration());
}

TEST(RunSettings, EveryKeyGivenIsTyped) {
  const auto p = toy({"output={log: false, frames_every: 3}", "target_frames=4",
                      "affordance={metric: {plugin: test_affordance}, action_radius: 0.002}",
                      "stop={loss_below: 1.0e-8, hold_steps: 2}"});
  EXPECT_FALSE(p->run.output.log);
  EXPECT_EQ(p->run.output.frames_every, 3);
  EXPECT_EQ(p->run.target_frames, 4);
  EXPECT_EQ(p->run.affordance_radius, 0.002);
  StopCriteria stop = p->run.stop;
  const Vector k = Vector::Zero(4);
  EXPECT_FALSE(stop.check(k, k, 5e-9, 1.0));  // 1 of 2 hold steps
  EXPECT_EQ(stop.check(k, k, 5e-9, 1.0), std::optional<std::string>("loss_below"));
  StopCriteria fresh = p->run.stop;  // each run copies the unheld criteria
  EXPECT_FALSE(fresh.check(k, k, 5e-9, 1.0));
}

TEST(RunSettings, AStopBoundOfTheWrongSizeIsAConfigErrorAtBuildTime) {
  // toy_model_based has 4 feature components: 2 bounds fit neither 1 nor 4.
  EXPECT_THROW(toy({"stop={feature_error_below: [1.0e-5, 1.0e-5]}"}), ConfigError);
}

}  // namespace
}  // namespace softafford::core
