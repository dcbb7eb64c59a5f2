// The target pattern of configs/hardware/multi_point_bench.yaml is reachable on the fake
// bench: it is what the bench's phantom (bench_tissue_3d.yaml) shows when contact 66 is moved
// by (-3, 2, 4) mm and contact 76 by (3, 4, -3) mm (ramped at the pipeline's action bound, one
// quasi-static solve per step). The test prints the measured pattern, which is how the targets
// were produced.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "softafford/simulated_world.hpp"
#include "softafford/testing/plugin_loader.hpp"

namespace softafford::fakes {
namespace {

Vector gridNode(int n, double spacing) {
  return Eigen::Vector3d(spacing * (n % 11), spacing * (n / 11), 0.0);
}

// Listed to 1 um (6 decimals); bound 2e-6 m per coordinate. The pattern is more than 1.5 mm
// from the rest positions (so not the trivial target).
TEST(BenchPattern, MultiPointBenchTargetsAreThePhantomsResponse) {
  const YAML::Node root = YAML::LoadFile(std::string(CONFIG_DIR) + "/multi_point_bench.yaml");
  const double spacing = root["model"]["mesh"]["spacing"].as<double>();
  std::ostringstream text;
  text << YAML::LoadFile(std::string(FAKES_DIR) + "/bench_tissue_3d.yaml");
  softafford::testing::PluginLoader plugins;
  plugins.context().dt = root["dt"].as<double>();
  auto world = plugins.create<SimulatedWorld>(text.str(), "bench_tissue");
  Vector contacts(6), markers(12);
  contacts << gridNode(66, spacing), gridNode(76, spacing);
  markers << gridNode(48, spacing), gridNode(52, spacing), gridNode(92, spacing),
      gridNode(96, spacing);
  world->configureContacts(3, contacts);
  world->configureMarkers(3, markers);
  static_cast<SensorSource&>(*world).start();
  static_cast<Actuator&>(*world).start();
  const Vector displacement = (Vector(6) << -3e-3, 2e-3, 4e-3, 3e-3, 4e-3, -3e-3).finished();
  const double step_norm = root["limits"]["max_action_norm"].as<double>();
  const int ramp = static_cast<int>(std::ceil(std::sqrt(34e-6) / step_norm));
  for (int k = 0; k < ramp; ++k) {
    world->command(displacement / ramp);
    world->advanceTo((k + 1) * plugins.context().dt);
  }
  const Vector measured = *world->trueMarkerPositions();
  std::printf("bench phantom markers after the displacement:");
  for (Index i = 0; i < measured.size(); ++i) std::printf(" %.6f", measured(i));
  std::printf("\n");
  const std::vector<double> targets = root["features"][0]["targets"].as<std::vector<double>>();
  ASSERT_EQ(targets.size(), 12u);
  const Vector listed = Eigen::Map<const Vector>(targets.data(), 12);
  EXPECT_LT((measured - listed).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_GT((listed - markers).norm(), 1.5e-3);
  static_cast<Actuator&>(*world).stop();
}

}  // namespace
}  // namespace softafford::fakes
