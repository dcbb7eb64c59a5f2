// Every key of the `jacobian_transpose` schema reaches the law: the plugin loaded by name with
// the key set acts as a JacobianTransposeController built from options with that value (the
// test's own reading), on a model of its own built the same way, and differently from the
// default. Pre-tension task on the pd model (contacts 55, 98, markers 93, 105), no clipping.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include <softafford/controller.hpp>
#include <softafford/deformation_model.hpp>
#include <softafford/feature_descriptor.hpp>
#include <softafford/testing/control_input_builder.hpp>
#include <softafford/testing/plugin_loader.hpp>

#include "jacobian_transpose.hpp"

namespace softafford::jacobian_transpose {
namespace {

constexpr const char* kModel = R"(
  plugin: pd
  mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
  fixed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  youngs_modulus: 1.0e4
  poisson_ratio: 0.4
)";

/// The first action of `make(loader)` on a fresh pre-tension scene (a bound of 1 m: no clip).
Vector firstAction(const std::function<std::shared_ptr<Controller>(testing::PluginLoader&)>& make) {
  testing::PluginLoader plugins;
  auto model = plugins.create<DeformationModel>(kModel, "model");
  auto distance = plugins.create<FeatureDescriptor>(
      "plugin: distance\nmarkers: [0, 1]\nline_deviation: true\ntarget_factor: 1.10\n",
      "features[0]");
  model->setContacts({55, 98});
  model->setMarkers({{{93}, {1.0}}, {{105}, {1.0}}});
  distance->configure(2, 2);
  // A few steps in: the Step Jacobian then differs from the static one (velocities).
  Vector push(4);
  push << -2e-4, 0.0, 2e-4, 0.0;
  const Vector reference = model->markerPositions();
  for (int k = 0; k < 3; ++k) model->step(push);
  const ControlInput in = testing::ControlInputBuilder(2, 2)
                              .model(*model)
                              .reference(reference)
                              .feature(*distance)
                              .maxActionNorm(1.0)
                              .build();
  auto controller = make(plugins);
  controller->reset(2, 2, 2);
  return controller->computeAction(in);
}

void expectKeyReachesTheLaw(const std::string& yaml, const JacobianTransposeOptions& options) {
  const Vector plugin = firstAction([&](testing::PluginLoader& p) {
    return p.create<Controller>("plugin: jacobian_transpose\n" + yaml, "controller");
  });
  const Vector expected = firstAction([&](testing::PluginLoader&) {
    return std::make_shared<JacobianTransposeController>(options);
  });
  const Vector fallback = firstAction([&](testing::PluginLoader& p) {
    return p.create<Controller>("plugin: jacobian_transpose\n", "controller");
  });
  const double match = (plugin - expected).norm() / expected.norm();
  const double effect = (expected - fallback).norm() / fallback.norm();
  std::string label = yaml;
  for (char& ch : label) ch = ch == '\n' ? ' ' : ch;
  std::printf("%-18s plugin vs options %.2e, value vs default %.3e (relative)\n", label.c_str(),
              match, effect);
  // Same law, same numbers on a model built the same way: measured 0; bound 1e-12.
  EXPECT_LT(match, 1e-12) << yaml;
  // Measured: gain 3 against 1: 2 (the action scales with the gain, no clipping); jacobian
  // step against static 0.678 (the sheet moving after three steps); bound 0.1.
  EXPECT_GT(effect, 0.1) << yaml;
}

TEST(JacobianTransposeKeys, EveryKeyReachesTheLaw) {
  JacobianTransposeOptions gain;
  gain.gain = 3.0;
  expectKeyReachesTheLaw("gain: 3.0\n", gain);
  JacobianTransposeOptions step;
  step.mode = JacobianMode::Step;
  expectKeyReachesTheLaw("jacobian: step\n", step);
}

}  // namespace
}  // namespace softafford::jacobian_transpose
