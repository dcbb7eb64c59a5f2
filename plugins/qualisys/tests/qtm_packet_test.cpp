// The QTM RT packet parser over byte spans: well-formed packets decode to the values encoded
// by the fake's independent encoder; every malformed packet of the corpus below is rejected
// with an error text (these cases also seed the fuzz target). Each malformed buffer is copied
// into an allocation of exactly its size, so AddressSanitizer catches any read past its end.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "fake_qtm.hpp"
#include "qtm_packet.hpp"

namespace softafford::qualisys {
namespace {

using Bytes = std::vector<std::uint8_t>;
using fakes::putF32;
using fakes::putI64;
using fakes::putU16;
using fakes::putU32;

std::optional<std::string> parseExact(const Bytes& bytes, DataFrame& frame,
                                      const ParseLimits& limits = {}) {
  // An exact-size heap copy: one byte past the end is a heap-buffer-overflow under ASan.
  auto copy = std::make_unique<std::uint8_t[]>(bytes.size() ? bytes.size() : 1);
  std::copy(bytes.begin(), bytes.end(), copy.get());
  return parseDataPacket(std::span<const std::uint8_t>(copy.get(), bytes.size()), frame, limits);
}

// A Data packet whose body is given raw, behind a header with the correct size.
Bytes data(std::int64_t ts, std::uint32_t frame, std::uint32_t components, const Bytes& rest) {
  Bytes body;
  putI64(body, ts);
  putU32(body, frame);
  putU32(body, components);
  body.insert(body.end(), rest.begin(), rest.end());
  return fakes::qtmPacket(3, body);
}

Bytes comp3D(std::uint32_t declared_size, std::uint32_t type, std::uint32_t count,
             int markers_written, int bytes_per_marker = 12) {
  Bytes c;
  putU32(c, declared_size);
  putU32(c, type);
  putU32(c, count);
  putU16(c, 0);
  putU16(c, 0);
  for (int i = 0; i < markers_written * bytes_per_marker / 4; ++i) putF32(c, 1.0f);
  return c;
}

TEST(QtmPacket, DecodesATwoMarkerFrameOfTheProtocolExample) {
  // protocols.md 1.5: 3D with 2 markers gives 24 + 8 + 8 + 24 = 64 bytes.
  const Bytes p = fakes::qtmData3D(42, 123456789, {{1.5f, -2.25f, 3000.f}, {4.f, 5.f, 6.f}});
  ASSERT_EQ(p.size(), 64u);
  DataFrame f;
  const auto error = parseExact(p, f);
  ASSERT_FALSE(error) << *error;
  EXPECT_EQ(f.frame_number, 42u);
  EXPECT_EQ(f.timestamp_us, 123456789);
  ASSERT_TRUE(f.has_3d);
  ASSERT_EQ(f.markers.size(), 2u);
  EXPECT_EQ(f.markers[0].x, 1.5f);
  EXPECT_EQ(f.markers[0].y, -2.25f);
  EXPECT_EQ(f.markers[0].z, 3000.f);
  EXPECT_EQ(f.markers[1].z, 6.f);
}

TEST(QtmPacket, SkipsOtherComponentsAndReads3DRes) {
  Bytes rest;
  Bytes analog;  // an unknown-to-us component of 20 bytes
  putU32(analog, 20);
  putU32(analog, 3);
  for (int i = 0; i < 3; ++i) putU32(analog, 0xdeadbeef);
  rest.insert(rest.end(), analog.begin(), analog.end());
  Bytes res;  // 3DRes: 16 bytes per marker (x, y, z, residual)
  putU32(res, 16 + 16);
  putU32(res, 9);
  putU32(res, 1);
  putU16(res, 7);
  putU16(res, 8);
  for (float v : {10.f, 20.f, 30.f, 0.5f}) putF32(res, v);
  rest.insert(rest.end(), res.begin(), res.end());
  DataFrame f;
  const auto error = parseExact(data(0, 1, 2, rest), f);
  ASSERT_FALSE(error) << *error;
  ASSERT_EQ(f.markers.size(), 1u);
  EXPECT_EQ(f.markers[0].z, 30.f);
  EXPECT_EQ(f.drop_rate_2d, 7);
  EXPECT_EQ(f.out_of_sync_rate, 8);
}

// 3DNoLabels (16 bytes a marker: x, y, z, u32 id) and 3DNoLabelsRes (20: + residual) beside a
// 3D component: both lists decoded, the ids kept.
TEST(QtmPacket, DecodesUnlabelledMarkersWithTheirIds) {
  for (const std::uint32_t type : {2u, 10u}) {
    const bool res = type == 10;
    Bytes nolabels;
    putU32(nolabels, 16 + 2 * (res ? 20 : 16));
    putU32(nolabels, type);
    putU32(nolabels, 2);
    putU16(nolabels, 0);
    putU16(nolabels, 0);
    for (const auto& [x, id] : {std::pair{11.f, 7u}, std::pair{-22.f, 9u}}) {
      for (float v : {x, 2.f * x, 3.f * x}) putF32(nolabels, v);
      putU32(nolabels, id);
      if (res) putF32(nolabels, 0.25f);
    }
    const Bytes labelled = comp3D(16 + 12, 1, 1, 1);
    Bytes rest = nolabels;
    rest.insert(rest.end(), labelled.begin(), labelled.end());
    DataFrame f;
    const auto error = parseExact(data(0, 3, 2, rest), f);
    ASSERT_FALSE(error) << *error;
    ASSERT_TRUE(f.has_3d_no_labels);
    ASSERT_EQ(f.unlabelled.size(), 2u);
    EXPECT_EQ(f.unlabelled[0].x, 11.f);
    EXPECT_EQ(f.unlabelled[0].z, 33.f);
    EXPECT_EQ(f.unlabelled[0].id, 7u);
    EXPECT_EQ(f.unlabelled[1].y, -44.f);
    EXPECT_EQ(f.unlabelled[1].id, 9u);
    ASSERT_TRUE(f.has_3d);
    EXPECT_EQ(f.markers.size(), 1u);
  }
}

TEST(QtmPacket, NaNMarkersAreKeptAsNaNNotZero) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  DataFrame f;
  ASSERT_FALSE(parseExact(fakes::qtmData3D(1, 0, {{nan, nan, nan}, {1.f, 2.f, 3.f}}), f));
  ASSERT_EQ(f.markers.size(), 2u);
  EXPECT_TRUE(std::isnan(f.markers[0].x));
  EXPECT_EQ(f.markers[1].x, 1.f);
}

TEST(QtmPacket, ADataPacketWithout3DParsesWithHas3DFalse) {
  DataFrame f;
  ASSERT_FALSE(parseExact(data(0, 1, 0, {}), f));
  EXPECT_FALSE(f.has_3d);
}

struct Case {
  const char* name;
  Bytes bytes;
  const char* expect;  // a fragment of the error text
};

std::vector<Case> corpus() {
  std::vector<Case> c;
  const Bytes good = fakes::qtmData3D(1, 0, {{1.f, 2.f, 3.f}, {4.f, 5.f, 6.f}});
  c.push_back({"empty", {}, "header needs 8 bytes"});
  c.push_back({"truncated header", Bytes(good.begin(), good.begin() + 5), "header needs 8 bytes"});
  for (std::size_t cut : {8u, 12u, 23u}) {  // size field says 64: a short buffer
    c.push_back({"truncated body", Bytes(good.begin(), good.begin() + cut), "differs from"});
  }
  {
    Bytes b = good;  // size field smaller than the buffer
    b[0] = 60;
    c.push_back({"size field smaller than the buffer", b, "differs from"});
  }
  {
    Bytes b = good;  // size field larger than the buffer
    b[0] = 100;
    c.push_back({"size field larger than the buffer", b, "differs from"});
  }
  {
    Bytes b = good;  // size field < 8
    b[0] = 4;
    c.push_back({"size below the header", b, "smaller than its header"});
  }
  {
    Bytes b = good;  // "negative" size: 0xFFFFFFF0 as u32
    b[0] = 0xF0, b[1] = b[2] = b[3] = 0xFF;
    c.push_back({"negative size", b, "exceeds the limit"});
  }
  {
    Bytes b = good;  // huge size: 512 MiB
    b[3] = 0x20;
    c.push_back({"huge size", b, "exceeds the limit"});
  }
  c.push_back({"wrong type", fakes::qtmPacket(1, {0}), "not a Data packet"});
  c.push_back({"data header cut", fakes::qtmPacket(3, Bytes(10, 0)), "24-byte header"});
  c.push_back({"component count overflow", data(0, 1, 0xFFFFFFFFu, {}), "component count"});
  c.push_back({"component count above what follows", data(0, 1, 3, comp3D(28, 1, 1, 1)),
               "starts past the end"});
  c.push_back({"component size below its header", data(0, 1, 1, comp3D(4, 1, 0, 0)),
               "component size field smaller"});
  c.push_back(
      {"component size past the end", data(0, 1, 1, comp3D(1000, 1, 1, 1)), "runs past the end"});
  c.push_back({"3D component without its count",
               data(0, 1, 1, Bytes{12, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}), "3D component shorter"});
  c.push_back({"marker count x 12 > size", data(0, 1, 1, comp3D(16 + 12, 1, 2, 1)),
               "cannot hold 2 markers of 12"});
  c.push_back({"marker count x 16 > size (3DRes)", data(0, 1, 1, comp3D(16 + 24, 9, 2, 2)),
               "cannot hold 2 markers of 16"});
  c.push_back({"marker count overflow", data(0, 1, 1, comp3D(16 + 12, 1, 0x40000000u, 1)),
               "exceeds the limit"});
  c.push_back({"marker count 2^32-1", data(0, 1, 1, comp3D(16 + 12, 1, 0xFFFFFFFFu, 1)),
               "exceeds the limit"});
  c.push_back({"3DNoLabels count x 16 > size", data(0, 1, 1, comp3D(16 + 24, 2, 2, 1, 24)),
               "3DNoLabels component of 40 bytes cannot hold 2 markers of 16"});
  c.push_back({"3DNoLabelsRes count x 20 > size", data(0, 1, 1, comp3D(16 + 32, 10, 2, 2, 16)),
               "cannot hold 2 markers of 20"});
  c.push_back({"3DNoLabels without its count",
               data(0, 1, 1, Bytes{12, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0}),
               "3DNoLabels component shorter"});
  return c;
}

TEST(QtmPacket, EveryMalformedPacketOfTheCorpusIsRejected) {
  for (const Case& k : corpus()) {
    DataFrame f;
    const auto error = parseExact(k.bytes, f);
    ASSERT_TRUE(error.has_value()) << k.name << ": accepted";
    EXPECT_NE(error->find(k.expect), std::string::npos) << k.name << ": '" << *error << "'";
  }
}

TEST(QtmPacket, EveryPrefixOfAGoodPacketIsRejectedAndTheWholeAccepted) {
  const Bytes good = fakes::qtmData3D(7, 1, {{1.f, 2.f, 3.f}, {4.f, 5.f, 6.f}, {7.f, 8.f, 9.f}});
  for (std::size_t n = 0; n < good.size(); ++n) {
    DataFrame f;
    EXPECT_TRUE(parseExact(Bytes(good.begin(), good.begin() + n), f)) << "prefix " << n;
  }
  DataFrame f;
  EXPECT_FALSE(parseExact(good, f));
  EXPECT_EQ(f.markers.size(), 3u);
}

TEST(QtmPacket, LimitsAreApplied) {
  const Bytes good = fakes::qtmData3D(1, 0, {{1.f, 2.f, 3.f}, {4.f, 5.f, 6.f}});
  DataFrame f;
  ParseLimits small;
  small.max_markers = 1;
  EXPECT_TRUE(parseExact(good, f, small));
  small = {};
  small.max_packet_size = 63;
  EXPECT_TRUE(parseExact(good, f, small));
  small.max_packet_size = 64;
  EXPECT_FALSE(parseExact(good, f, small));
}

TEST(QtmPacket, HeadersTextAndEvents) {
  PacketHeader h;
  const Bytes cmd = makeTextPacket(PacketType::Command, "Version 1.28");
  ASSERT_FALSE(parseHeader(cmd, h));
  EXPECT_EQ(h.size, 8u + 12u + 1u);  // the NUL counts
  EXPECT_EQ(h.type, 1u);
  EXPECT_EQ(bodyText(std::span<const std::uint8_t>(cmd).subspan(8)), "Version 1.28");
  const Bytes no_nul{'a', 'b'};
  EXPECT_EQ(bodyText(no_nul), "ab");
  const Bytes event{4};
  EXPECT_EQ(parseEventBody(event), 4);
  EXPECT_FALSE(parseEventBody(Bytes{}));
  EXPECT_FALSE(parseEventBody(Bytes{1, 2}));
}

}  // namespace
}  // namespace softafford::qualisys
