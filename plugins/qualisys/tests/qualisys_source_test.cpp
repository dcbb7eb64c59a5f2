// The qualisys SensorSource against the fake QTM server on 127.0.0.1: handshake and version
// negotiation, label mapping and the mocap-to-tissue transform, occlusion, malformed packets,
// reconnection and staleness. Waits are bounded failure guards (FakeQtm::waitFor), never
// timing asserts.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "fake_qtm.hpp"
#include "qualisys_schema.hpp"
#include "qualisys_source.hpp"
#include "yaml_value.hpp"

namespace softafford::qualisys {
namespace {

using fakes::FakeQtm;
using fakes::FakeQtmOptions;

FakeQtmOptions threeLabels() {
  FakeQtmOptions o;
  o.labels = {"back", "front", "side"};  // QTM's order differs from the pipeline's
  o.positions_mm = {{100.f, 200.f, 300.f}, {-50.f, 25.f, 10.f}, {1.f, 2.f, 3.f}};
  return o;
}

/// The driver's limits on the wall clock, unless `extra` sets them (the tests of those limits):
/// frame_timeout 5 s and connect_timeout 10 s, far above the stalls of a loaded machine
/// (0.33-0.38 s measured at load 16 on 2 cores, tests/fakes/bench_pipeline_test.cpp), so that
/// no test sees a connection dropped or a handshake timed out because of the load.
Value params(int port, const std::string& extra = "", const std::string& labels = "[front, back]") {
  std::string limits;
  if (extra.find("frame_timeout") == std::string::npos) limits += "  frame_timeout: 5.0\n";
  if (extra.find("connect_timeout") == std::string::npos) limits += "  connect_timeout: 10\n";
  const std::string yaml = "sensor:\n  port: " + std::to_string(port) + "\n  labels: " + labels +
                           "\n  frequency: 200\n  reconnect_min: 0.02\n  reconnect_max: 0.1\n" +
                           limits + extra;
  Value root = core::parseYamlString(yaml, "qualisys.yaml");
  std::vector<Diagnostic> out;
  qualisysSchema()->validate(*root.find("sensor"), "qualisys", out);
  EXPECT_TRUE(out.empty()) << (out.empty() ? "" : out[0].str());
  return root.at("sensor");
}

std::unique_ptr<QualisysSource> make(int port, const std::string& extra = "", int d = 3) {
  auto s = std::make_unique<QualisysSource>(params(port, extra), PluginContext{});
  s->configureMarkers(d, Vector::Zero(2 * d));
  return s;
}

std::uint64_t frames(const QualisysSource& s) {
  return s.stats().frames;
}

// The RuntimeFault text of start(), or "started" if it did not throw.
std::string startFault(QualisysSource& s) {
  try {
    s.start();
  } catch (const RuntimeFault& e) {
    return e.what();
  }
  return "started";
}

TEST(QualisysSource, StreamsLabelledMarkersInMetresInTheTissueFrame) {
  FakeQtm fake(threeLabels());
  // R: 90 degrees about z (x_tissue = -y_mocap, y_tissue = x_mocap); t in m.
  auto s = make(fake.port(),
                "  rotation: [0, -1, 0, 1, 0, 0, 0, 0, 1]\n  translation: [0.1, 0.2, 0.3]\n");
  EXPECT_FALSE(s->latest(0.0));  // nothing before start
  s->start();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= 5; }));
  const auto f = s->latest(10.0);
  ASSERT_TRUE(f);
  ASSERT_EQ(f->positions.size(), 6);
  ASSERT_EQ(f->valid, (std::vector<bool>{true, true}));
  // Pipeline marker 0 is "front" = QTM slot 1 = (-50, 25, 10) mm.
  EXPECT_NEAR(f->positions[0], 0.1 - 0.025, 1e-9);
  EXPECT_NEAR(f->positions[1], 0.2 - 0.050, 1e-9);
  EXPECT_NEAR(f->positions[2], 0.3 + 0.010, 1e-9);
  // Pipeline marker 1 is "back" = QTM slot 0 = (100, 200, 300) mm.
  EXPECT_NEAR(f->positions[3], 0.1 - 0.200, 1e-9);
  EXPECT_NEAR(f->positions[4], 0.2 + 0.100, 1e-9);
  EXPECT_NEAR(f->positions[5], 0.3 + 0.300, 1e-9);
  EXPECT_LE(f->timestamp, 10.0);  // received before `now`
  EXPECT_GT(f->frame, 0u);
  const QualisysStats st = s->stats();
  EXPECT_EQ(st.version, "1.28");
  EXPECT_EQ(st.connections, 1u);
  EXPECT_EQ(st.events, 2u);  // an Event before each of the 2 replies, skipped while waiting
  EXPECT_EQ(st.rejected, 0u);
  s->stop();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return fake.commands().size() >= 4; }));
  const auto cmds = fake.commands();
  EXPECT_EQ(cmds[0], "Version 1.28");
  EXPECT_EQ(cmds[1], "GetParameters 3D");
  EXPECT_EQ(cmds[2], "StreamFrames Frequency:200 3D");
  EXPECT_EQ(cmds.back(), "StreamFrames Stop");  // the clean stop
}

TEST(QualisysSource, TwoDimensionalPipelinesUseTheTissuePlane) {
  FakeQtm fake(threeLabels());
  auto s = make(fake.port(), "  translation: [0.5, 0, 0]\n", 2);
  s->start();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= 2; }));
  const auto f = s->latest(1.0);
  ASSERT_TRUE(f);
  ASSERT_EQ(f->positions.size(), 4);
  EXPECT_NEAR(f->positions[0], 0.5 - 0.050, 1e-9);
  EXPECT_NEAR(f->positions[1], 0.025, 1e-9);
  EXPECT_NEAR(f->positions[2], 0.5 + 0.100, 1e-9);
  EXPECT_NEAR(f->positions[3], 0.200, 1e-9);
}

TEST(QualisysSource, NegotiatesDownToTheServersVersion) {
  FakeQtmOptions o = threeLabels();
  o.max_version_minor = 23;
  FakeQtm fake(o);
  auto s = make(fake.port());
  s->start();
  EXPECT_EQ(s->stats().version, "1.23");
  const auto cmds = fake.commands();
  ASSERT_GE(cmds.size(), 6u);
  EXPECT_EQ(cmds[0], "Version 1.28");
  EXPECT_EQ(cmds[5], "Version 1.23");
  EXPECT_EQ(cmds[6], "GetParameters 3D");
}

TEST(QualisysSource, OccludedMarkersAreInvalidAndRecover) {
  FakeQtm fake(threeLabels());
  auto s = make(fake.port());
  s->start();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= 2; }));
  fake.setOccluded(0, true);  // QTM's "back" = pipeline marker 1
  ASSERT_TRUE(FakeQtm::waitFor([&] {
    auto f = s->latest(0.0);
    return f && !f->valid[1];
  }));
  auto f = s->latest(0.0);
  EXPECT_TRUE(f->valid[0]);
  EXPECT_NEAR(f->positions[0], -0.050, 1e-9);  // the visible marker is still right
  fake.setOccluded(0, false);
  ASSERT_TRUE(FakeQtm::waitFor([&] {
    auto g = s->latest(0.0);
    return g && g->valid[1];
  }));
  EXPECT_NEAR(s->latest(0.0)->positions[3], 0.100, 1e-9);
}

TEST(QualisysSource, MalformedDataPacketsAreRejectedAndTheStreamGoesOn) {
  FakeQtm fake(threeLabels());
  auto s = make(fake.port());
  s->start();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= 2; }));
  // Framing intact, content bad: each is rejected, the connection is kept.
  std::vector<std::uint8_t> body;
  fakes::putI64(body, 0);
  fakes::putU32(body, 1);
  fakes::putU32(body, 0xFFFFFFFFu);  // component count overflow
  fake.inject(fakes::qtmPacket(3, body));
  std::vector<std::uint8_t> many = fakes::qtmData3D(1, 0, {{1.f, 1.f, 1.f}});
  many[28] = 0xFF;  // marker count 255 in a component that holds 1
  fake.inject(many);
  fake.inject(fakes::qtmPacket(3, std::vector<std::uint8_t>(4, 0)));  // short Data body
  fake.inject(fakes::qtmPacket(6, {1, 2, 3}));                        // Event of 11 bytes
  ASSERT_TRUE(FakeQtm::waitFor([&] { return s->stats().rejected >= 4; }));
  const auto before = frames(*s);
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= before + 3; }));
  EXPECT_EQ(s->stats().rejected, 4u);
  EXPECT_EQ(s->stats().connections, 1u);
  EXPECT_EQ(fake.connections(), 1);
}

TEST(QualisysSource, BrokenFramingDropsTheConnectionAndReconnects) {
  FakeQtm fake(threeLabels());
  auto s = make(fake.port(), "  max_packet_size: 4096\n");
  s->start();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= 2; }));
  std::vector<std::uint8_t> huge;
  fakes::putU32(huge, 1u << 30);  // oversized: the stream cannot be resynchronised
  fakes::putU32(huge, 3);
  fake.inject(huge);
  ASSERT_TRUE(FakeQtm::waitFor([&] { return s->stats().connections >= 2; }));
  std::vector<std::uint8_t> tiny;
  fakes::putU32(tiny, 4);  // size smaller than the header
  fakes::putU32(tiny, 3);
  fake.inject(tiny);
  ASSERT_TRUE(FakeQtm::waitFor([&] { return s->stats().connections >= 3; }));
  const auto before = frames(*s);
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= before + 3; }));
  EXPECT_EQ(s->stats().connection_losses, 2u);
  EXPECT_EQ(fake.connections(), 3);
}

TEST(QualisysSource, ReconnectsAfterADroppedConnection) {
  FakeQtm fake(threeLabels());
  auto s = make(fake.port());
  s->start();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= 2; }));
  fake.disconnectAfter(3);
  ASSERT_TRUE(FakeQtm::waitFor([&] { return s->stats().connections >= 2; }));
  const auto before = frames(*s);
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= before + 5; }));
  EXPECT_EQ(s->stats().connection_losses, 1u);
  EXPECT_EQ(fake.connections(), 2);
  const auto cmds = fake.commands();  // the second session repeats the handshake
  EXPECT_EQ(std::count(cmds.begin(), cmds.end(), "GetParameters 3D"), 2);
}

TEST(QualisysSource, AStalledStreamKeepsItsLastFrameAndAges) {
  FakeQtm fake(threeLabels());
  // frame_timeout 2 s: 5x the stalls of a loaded machine (params), so the drop is the stall's.
  auto s = make(fake.port(), "  frame_timeout: 2.0\n");
  s->start();
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= 2; }));
  fake.setStalled(true);
  // Stalled: the frame counter stops; the client drops the silent connection after
  // frame_timeout (2 s) and keeps trying.
  ASSERT_TRUE(FakeQtm::waitFor([&] { return s->stats().connection_losses >= 1; }));
  const auto a = s->latest(100.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto b = s->latest(100.0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->frame, b->frame);
  EXPECT_GE(100.0 - a->timestamp, 2.0);          // at least frame_timeout old
  EXPECT_GE(a->timestamp - b->timestamp, 0.05);  // it keeps ageing: the core's timeout fires
  fake.setStalled(false);
  const auto resumed = frames(*s);
  ASSERT_TRUE(FakeQtm::waitFor([&] { return frames(*s) >= resumed + 3; }));
}

TEST(QualisysSource, UnreachableServerIsARuntimeFaultAtStart) {
  int port;
  {
    FakeQtm gone(threeLabels());
    port = gone.port();
  }  // closed: connections are refused
  auto s = make(port, "  connect_timeout: 0.5\n");
  EXPECT_THROW(s->start(), RuntimeFault);
}

TEST(QualisysSource, AServerThatNeverStreamsIsARuntimeFaultAtStart) {
  FakeQtm fake(threeLabels());
  fake.setStalled(true);  // handshake fine, no frame
  // connect_timeout also bounds each handshake reply: 0.3 s was too short at load 16 on two
  // cores (the fault was 'waiting for a packet: timed out', in the handshake); 3 s is 8x the
  // stalls measured there.
  auto s = make(fake.port(), "  connect_timeout: 3.0\n");
  const std::string fault = startFault(*s);
  EXPECT_NE(fault.find("no 3D frame arrived within connect_timeout"), std::string::npos) << fault;
  EXPECT_FALSE(s->latest(0.0));
}

TEST(QualisysSource, AMissingLabelIsARuntimeFaultNamingIt) {
  FakeQtmOptions o = threeLabels();
  o.labels = {"back", "side", "other"};
  FakeQtm fake(o);
  auto s = make(fake.port());
  const std::string fault = startFault(*s);
  EXPECT_NE(fault.find("label 'front' is not among QTM's 3D labels [back, side, other]"),
            std::string::npos)
      << fault;
}

TEST(QualisysSource, BadConfigurationsAreLocatedConfigErrors) {
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { make(1, "", 3)->configureMarkers(3, Vector::Zero(9)); })
                .find("qualisys.yaml:3:11: error: sensor.labels (qualisys): 2 labels for the "
                      "pipeline's 3 markers"),
            std::string::npos);
  EXPECT_NE(message([] {
              make(1, "  rotation: [1, 0, 0, 0, 1, 0, 0, 0, -1]\n");
            }).find("sensor.rotation (qualisys): not a proper rotation"),
            std::string::npos);
  EXPECT_NE(
      message([] {
        QualisysSource(params(1, "", "3"), PluginContext{});
      }).find("qualisys.yaml:3:11: error: sensor.labels (qualisys): a list of QTM label names"),
      std::string::npos);
}

}  // namespace
}  // namespace softafford::qualisys
