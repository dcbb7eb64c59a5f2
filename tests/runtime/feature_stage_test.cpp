// The features stage on the toy pipeline (test_feature: kappa = s, kappa* = s0 + offset,
// unit weights, marker targets s0 + offset): targets latched once, then kappa, dkappa/ds and
// the loss at each step; the marker RMSE over the targeted markers.
#include "feature_stage.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline.hpp"
#include "plugin_registry.hpp"
#include "run_logger.hpp"

namespace softafford::core {
namespace {

TEST(FeatureStage, LatchesTheTargetsOnceAndEvaluatesAgainstThem) {
  RunLogger logger;
  PluginRegistry registry({TEST_PLUGIN_DIR}, logger);
  auto p = buildPipeline(
      loadPipelineConfig(std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml", {}, registry),
      registry);
  FeatureStage stage(p->features);
  EXPECT_EQ(stage.values().loss, 0.0);  // nothing evaluated yet
  const Vector s0 = p->marker_rest;     // markers 7 = (0.05, 0.025), 17 = (0.05, 0.075)
  const LatchedTargets& targets = stage.latch(s0);
  Vector expected(4);
  expected << 0.054, 0.025, 0.054, 0.075;  // offset (0.004, 0) on each marker
  EXPECT_TRUE(targets.kappa.isApprox(expected, 1e-15));
  EXPECT_TRUE(targets.markers.isApprox(expected, 1e-15));
  EXPECT_EQ(targets.used, (std::vector<bool>{true, true}));
  EXPECT_TRUE(targets.has_markers);
  EXPECT_NEAR(*targets.markerRmse(s0, 2), 0.004, 1e-15);

  Vector s = s0;
  s[0] += 0.001;  // marker 0 moved 1 mm towards its target
  const FeatureValues& f = stage.evaluate(s);
  EXPECT_EQ(f.kappa, s);
  EXPECT_EQ(f.dkappa_ds, Matrix::Identity(4, 4));
  EXPECT_NEAR(f.loss, 0.5 * (0.003 * 0.003 + 0.004 * 0.004), 1e-18);
  EXPECT_EQ(stage.weights(), Vector::Ones(4));
}

TEST(FeatureStage, MarkerRmseCountsOnlyTheTargetedMarkers) {
  LatchedTargets targets;
  targets.markers = Vector::Zero(4);
  targets.used = {false, true};
  Vector s(4);
  s << 3.0, 4.0, 0.0, 0.5;  // marker 0 untargeted (5 away), marker 1 0.5 away
  EXPECT_DOUBLE_EQ(*targets.markerRmse(s, 2), 0.5);
  targets.used = {};  // no flags: every marker counts
  EXPECT_DOUBLE_EQ(*targets.markerRmse(s, 2), std::sqrt((25.0 + 0.25) / 2));
  targets.used = {false, false};
  EXPECT_FALSE(targets.markerRmse(s, 2));
}

}  // namespace
}  // namespace softafford::core
