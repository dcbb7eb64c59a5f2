// The multi-point pipelines' target patterns are reachable: each is what the pipeline's own
// world (plant) shows when its contacts are moved by a known displacement (ramped at the
// pipeline's action bound, then held until the sheet is at rest). This test builds the world
// of the pipeline file by name, applies that displacement and compares its true marker
// positions with `features[0].targets` of the file; it prints the measured pattern, which is
// how the targets were produced.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "softafford/simulated_world.hpp"
#include "softafford/testing/plugin_loader.hpp"

namespace softafford::adaptive {
namespace {

/// Rest position of node `n` of the authors' 11 x 11 grid (spacing 0.01 m), in d = 2 or 3
/// (z = 0: the sheet's plane).
Vector gridNode(int n, int d) {
  Vector p = Vector::Zero(d);
  p(0) = 0.01 * (n % 11);
  p(1) = 0.01 * (n / 11);
  return p;
}

Vector stack(const std::vector<int>& nodes, int d) {
  Vector out(d * static_cast<Index>(nodes.size()));
  for (std::size_t k = 0; k < nodes.size(); ++k) out.segment(d * k, d) = gridNode(nodes[k], d);
  return out;
}

struct Pattern {
  Vector measured, listed;
};

/// Moves the contacts of `config` by `displacement` (d*l, m) in steps of at most `step_norm`
/// per contact, holds them for `hold_steps` control periods, and returns the world's true
/// markers next to the file's targets.
Pattern plantPattern(const std::string& config, const Vector& displacement, int hold_steps) {
  const YAML::Node root = YAML::LoadFile(config);
  const int d = static_cast<int>(displacement.size() / root["contacts"].size());
  std::ostringstream world_yaml;
  world_yaml << root["world"];
  softafford::testing::PluginLoader plugins;
  plugins.context().dt = root["dt"].as<double>();
  plugins.context().seed = root["seed"].as<std::uint64_t>();
  auto world = plugins.create<SimulatedWorld>(world_yaml.str(), "world");
  const double dt = root["dt"].as<double>();
  const double step_norm = root["limits"]["max_action_norm"].as<double>();
  world->configureContacts(d, stack(root["contacts"].as<std::vector<int>>(), d));
  world->configureMarkers(d, stack(root["markers"].as<std::vector<int>>(), d));
  static_cast<SensorSource&>(*world).start();
  static_cast<Actuator&>(*world).start();
  double longest = 0.0;
  for (Index c = 0; c < displacement.size(); c += d)
    longest = std::max(longest, displacement.segment(c, d).norm());
  const int ramp = static_cast<int>(std::ceil(longest / step_norm));
  int k = 0;
  for (; k < ramp; ++k) {
    world->command(displacement / ramp);
    world->advanceTo((k + 1) * dt);
  }
  for (; k < ramp + hold_steps; ++k) {
    world->command(Vector::Zero(displacement.size()));
    world->advanceTo((k + 1) * dt);
  }
  Pattern out;
  out.measured = *world->trueMarkerPositions();
  const std::vector<double> targets = root["features"][0]["targets"].as<std::vector<double>>();
  out.listed = Eigen::Map<const Vector>(targets.data(), static_cast<Index>(targets.size()));
  std::printf("%s: plant markers after the displacement:", config.c_str());
  for (Index i = 0; i < out.measured.size(); ++i) std::printf(" %.6f", out.measured(i));
  std::printf("\n");
  static_cast<Actuator&>(*world).stop();
  return out;
}

// 2D: contacts 66 and 76 moved by (-3, 2) mm and (3, 4) mm. The file lists the pattern to
// 1 um (6 decimals); measured difference below that; bound 2e-6 m per coordinate. The
// pattern is 1.6-4.6 mm from the rest positions (so not the trivial target).
TEST(PlantPattern, MultiPoint2dTargetsAreThePlantsResponse) {
  const Vector displacement = (Vector(4) << -3e-3, 2e-3, 3e-3, 4e-3).finished();
  const Pattern p = plantPattern(std::string(PROJECT_CONFIG_DIR) + "/paper/multi_point_2d.yaml",
                                 displacement, 200);
  ASSERT_EQ(p.listed.size(), 8);
  EXPECT_LT((p.measured - p.listed).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_GT((p.listed - stack({48, 52, 92, 96}, 2)).norm(), 1.5e-3);
}

}  // namespace
}  // namespace softafford::adaptive

namespace softafford::adaptive {
namespace {

// 3D sheet (a triangle surface with bending): contacts 66 and 76 moved by (-3, 2, 4) mm and
// (3, 4, -3) mm, out of the sheet's plane too. Same bounds as in 2D.
TEST(PlantPattern, MultiPoint3dTargetsAreThePlantsResponse) {
  const Vector displacement = (Vector(6) << -3e-3, 2e-3, 4e-3, 3e-3, 4e-3, -3e-3).finished();
  const Pattern p = plantPattern(std::string(PROJECT_CONFIG_DIR) + "/paper/multi_point_3d.yaml",
                                 displacement, 200);
  ASSERT_EQ(p.listed.size(), 12);
  EXPECT_LT((p.measured - p.listed).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_GT((p.listed - stack({48, 52, 92, 96}, 3)).norm(), 1.5e-3);
}

}  // namespace
}  // namespace softafford::adaptive

namespace softafford::adaptive {
namespace {

// Surface with bending under gravity (experiment 6): both contacts on the top edge moved by
// (-4, 3, 10) mm and (4, 2, -6) mm from the settled sheet. Same bounds.
TEST(PlantPattern, SurfaceBendingTargetsAreThePlantsResponse) {
  const Vector displacement = (Vector(6) << -4e-3, 3e-3, 10e-3, 4e-3, 2e-3, -6e-3).finished();
  const Pattern p = plantPattern(
      std::string(PROJECT_CONFIG_DIR) + "/paper/surface_bending_mpc.yaml", displacement, 200);
  ASSERT_EQ(p.listed.size(), 12);
  EXPECT_LT((p.measured - p.listed).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_GT((p.listed - stack({44, 54, 88, 98}, 3)).norm(), 1.5e-3);
}

}  // namespace
}  // namespace softafford::adaptive
