// The qualisys source with unlabelled markers (`component: 3DNoLabels`) against the fake QTM
// server: each pipeline marker takes the nearest unlabelled marker within association_gate of
// where it was last seen (its rest position first), whatever QTM's order; strays, occlusion
// and jumps beyond the gate; the key checks. And the association function alone.
#include <gtest/gtest.h>

#include <cmath>

#include "fake_qtm.hpp"
#include "marker_association.hpp"
#include "qualisys_schema.hpp"
#include "qualisys_source.hpp"
#include "softafford/config_error.hpp"
#include "yaml_value.hpp"

namespace softafford::qualisys {
namespace {

using fakes::FakeQtm;
using fakes::FakeQtmOptions;

// Three markers seen by QTM (mm, QTM's frame = the tissue frame here), streamed unlabelled in
// an order that changes every frame, and a stray reflection far from all of them.
FakeQtmOptions unlabelled() {
  FakeQtmOptions o;
  o.labels = {"a", "b", "c"};
  o.positions_mm = {{100.f, 200.f, 0.f}, {-50.f, 25.f, 10.f}, {40.f, 40.f, 40.f}};
  o.unlabelled_positions = true;
  o.stray_mm = {{400.f, 400.f, 400.f}};
  return o;
}

// frame_timeout 5 s and connect_timeout 10 s: far above the stalls of a loaded machine
// (qualisys_source_test.cpp, params), so no connection is dropped because of the load.
Value params(int port, const std::string& extra) {
  const std::string yaml = "sensor:\n  port: " + std::to_string(port) +
                           "\n  frequency: 200\n  frame_timeout: 5.0\n  connect_timeout: 10\n" +
                           extra;
  Value root = core::parseYamlString(yaml, "qualisys.yaml");
  std::vector<Diagnostic> out;
  qualisysSchema()->validate(*root.find("sensor"), "qualisys", out);
  EXPECT_TRUE(out.empty()) << (out.empty() ? "" : out[0].str());
  return root.at("sensor");
}

// Pipeline markers 0 and 1 rest 2 mm away from QTM's markers 1 and 0 (so the association,
// not the order, decides).
Vector restNearSecondAndFirst() {
  return (Vector(6) << -0.048, 0.025, 0.010, 0.100, 0.198, 0.0).finished();
}

std::unique_ptr<QualisysSource> make(int port, const std::string& extra, const Vector& rest) {
  auto s = std::make_unique<QualisysSource>(params(port, "  component: 3DNoLabels\n" + extra),
                                            PluginContext{});
  s->configureMarkers(3, rest);
  return s;
}

TEST(QualisysUnlabelled, EachMarkerTakesTheNearestUnlabelledMarkerWhateverQtmsOrder) {
  FakeQtm fake(unlabelled());
  auto s = make(fake.port(), "", restNearSecondAndFirst());
  s->start();
  // Several frames: QTM's order rotates every frame, the result must not.
  for (std::uint64_t seen = 0; seen < 3; ++seen) {
    const std::uint64_t before = s->stats().frames;
    ASSERT_TRUE(FakeQtm::waitFor([&] { return s->stats().frames > before; }));
    const auto f = s->latest(1.0);
    ASSERT_TRUE(f);
    ASSERT_EQ(f->valid, (std::vector<bool>{true, true}));
    EXPECT_NEAR(f->positions[0], -0.050, 1e-7);  // QTM's marker 1 (float32 mm)
    EXPECT_NEAR(f->positions[1], 0.025, 1e-7);
    EXPECT_NEAR(f->positions[2], 0.010, 1e-7);
    EXPECT_NEAR(f->positions[3], 0.100, 1e-7);  // QTM's marker 0
    EXPECT_NEAR(f->positions[4], 0.200, 1e-7);
    EXPECT_NEAR(f->positions[5], 0.000, 1e-7);
  }
  EXPECT_EQ(s->stats().rejected, 0u);
  s->stop();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return fake.commands().size() >= 3; }));
  const auto cmds = fake.commands();
  EXPECT_EQ(cmds[0], "Version 1.28");
  EXPECT_EQ(cmds[1], "StreamFrames Frequency:200 3DNoLabels");  // no labels asked for
  EXPECT_EQ(cmds.back(), "StreamFrames Stop");
}

// Negative control: a gate below the 2 mm between rest and measured leaves both invalid.
TEST(QualisysUnlabelled, AGateBelowTheOffsetAssociatesNothing) {
  FakeQtm fake(unlabelled());
  auto s = make(fake.port(), "  association_gate: 0.0015\n", restNearSecondAndFirst());
  s->start();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return s->stats().frames >= 3; }));
  const auto f = s->latest(1.0);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->valid, (std::vector<bool>{false, false}));
}

// A marker followed in steps smaller than the gate stays associated far beyond the gate from
// its rest position; an occluded one is invalid (never another marker's position); a jump
// beyond the gate makes it invalid instead of taking the stray.
TEST(QualisysUnlabelled, MarkersAreTrackedOcclusionAndJumpsAreInvalid) {
  FakeQtmOptions o = unlabelled();
  FakeQtm fake(o);
  auto s = make(fake.port(), "", restNearSecondAndFirst());
  s->start();
  auto positions = o.positions_mm;
  auto frameWith = [&](double x0_m) {
    EXPECT_TRUE(FakeQtm::waitFor([&] {
      const auto f = s->latest(1.0);
      return f && f->valid[1] && std::abs(f->positions[3] - x0_m) < 1e-6;
    })) << "pipeline marker 1 never at x = "
        << x0_m;
  };
  for (int k = 1; k <= 10; ++k) {  // QTM's marker 0 moves 3 mm per step: 30 mm in all
    positions[0][0] = 100.f + 3.f * k;
    fake.setPositions(positions);
    frameWith(0.100 + 0.003 * k);
  }
  fake.setOccluded(1, true);  // pipeline marker 0
  ASSERT_TRUE(FakeQtm::waitFor([&] {
    const auto f = s->latest(1.0);
    return f && !f->valid[0];
  }));
  EXPECT_TRUE(s->latest(1.0)->valid[1]);
  positions[0][0] = 150.f;  // a 20 mm jump (gate 5 mm)
  fake.setPositions(positions);
  ASSERT_TRUE(FakeQtm::waitFor([&] {
    const auto f = s->latest(1.0);
    return f && !f->valid[1];
  }));
  fake.setOccluded(1, false);  // seen again where it was: associated again
  ASSERT_TRUE(FakeQtm::waitFor([&] {
    const auto f = s->latest(1.0);
    return f && f->valid[0] && std::abs(f->positions[0] + 0.050) < 1e-6;
  }));
}

TEST(QualisysUnlabelled, LabelsAreRefusedWithNoLabelsAndRequiredWithLabels) {
  try {
    QualisysSource s(params(22223, "  component: 3DNoLabels\n  labels: [a, b]\n"), {});
    FAIL() << "labels with 3DNoLabels accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("qualisys.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not used with component 3DNoLabels"), std::string::npos)
        << e.what();
  }
  try {
    QualisysSource s(params(22223, ""), {});
    FAIL() << "component 3D without labels accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("labels: required with component 3D"), std::string::npos)
        << e.what();
  }
}

// The association alone: greedy by distance, each measured marker used once, in d = 2 only
// the plane counts.
TEST(MarkerAssociation, NearestWithinTheGateEachMeasuredMarkerOnce) {
  using V = Eigen::Vector3d;
  const std::vector<V> expected = {V(0, 0, 0), V(0.010, 0, 0), V(0.1, 0.1, 0)};
  // Measured 1 is 1 mm from expected 1 and 9 mm from expected 0; measured 0 is 3 mm from
  // expected 0; nothing near expected 2.
  const std::vector<V> measured = {V(0.003, 0, 0), V(0.011, 0, 0), V(0.5, 0.5, 0)};
  EXPECT_EQ(associateMarkers(expected, measured, 0.005, 3), (std::vector<int>{0, 1, -1}));
  // Gate 10 mm: expected 0 could take measured 1 too, but measured 0 is nearer.
  EXPECT_EQ(associateMarkers(expected, measured, 0.010, 3), (std::vector<int>{0, 1, -1}));
  // Two expected markers competing for one measured marker: the nearer wins.
  EXPECT_EQ(associateMarkers(expected, {V(0.006, 0, 0)}, 0.010, 3), (std::vector<int>{-1, 0, -1}));
  // d = 2: 8 mm out of the plane does not count.
  EXPECT_EQ(associateMarkers({V(0, 0, 0)}, {V(0.001, 0, 0.008)}, 0.005, 2), (std::vector<int>{0}));
  EXPECT_EQ(associateMarkers({V(0, 0, 0)}, {V(0.001, 0, 0.008)}, 0.005, 3), (std::vector<int>{-1}));
  // NaN (never associated).
  EXPECT_EQ(associateMarkers({V(0, 0, 0)}, {V(NAN, 0, 0)}, 0.005, 3), (std::vector<int>{-1}));
}

}  // namespace
}  // namespace softafford::qualisys
