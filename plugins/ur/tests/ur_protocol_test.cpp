// RTDE codec: exact bytes of the requests, round trips, and a replay of the malformed-packet
// corpus (corpus/rtde, written by corpus/make_corpus.py; also the fuzzer's seed corpus).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rtde_protocol.hpp"

namespace softafford::ur {
namespace {

Recipe driverOutputRecipe() {
  return Recipe{1,
                {FieldType::Double, FieldType::Vector6d, FieldType::Int32, FieldType::Int32,
                 FieldType::Uint32, FieldType::Uint32}};
}

Bytes readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(RtdeCodec, RequestsHaveTheDocumentedBytes) {
  // V: size 5 (header included), type 86, u16 version 2, big-endian.
  EXPECT_EQ(encodeProtocolVersionRequest(2), (Bytes{0x00, 0x05, 86, 0x00, 0x02}));
  // O: size 3 + 8 + 9, f64 125.0 = 0x405F400000000000, then "a,bc".
  const Bytes o = encodeOutputSetup(125.0, {"a", "bc"});
  EXPECT_EQ(o, (Bytes{0x00, 15, 79, 0x40, 0x5F, 0x40, 0, 0, 0, 0, 0, 'a', ',', 'b', 'c'}));
  EXPECT_EQ(encodeInputSetup({"x"}), (Bytes{0x00, 0x04, 73, 'x'}));
  // U: id, INT32 -2, DOUBLE 1.0.
  FieldValue i, d;
  i.integer = -2;
  d.reals[0] = 1.0;
  EXPECT_EQ(encodeDataPackage(2, {FieldType::Int32, FieldType::Double}, {i, d}),
            (Bytes{0x00, 16, 85, 2, 0xff, 0xff, 0xff, 0xfe, 0x3f, 0xf0, 0, 0, 0, 0, 0, 0}));
}

TEST(RtdeCodec, RecipeReplyErrorsNameTheField) {
  const std::vector<std::string> names = {"timestamp", "bogus"};
  std::string list = "DOUBLE,NOT_FOUND";
  Bytes body{1};
  body.insert(body.end(), list.begin(), list.end());
  Parsed<Recipe> r = parseRecipeReply(body, names);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error.find("bogus (NOT_FOUND)"), std::string::npos) << r.error;
  list = "DOUBLE,IN_USE";
  body = {1};
  body.insert(body.end(), list.begin(), list.end());
  r = parseRecipeReply(body, names);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error.find("bogus is owned by another client"), std::string::npos) << r.error;
  list = "DOUBLE";  // one type for two names
  body = {1};
  body.insert(body.end(), list.begin(), list.end());
  EXPECT_FALSE(parseRecipeReply(body, names));
  list = "DOUBLE,INT32";
  body = {3};
  body.insert(body.end(), list.begin(), list.end());
  r = parseRecipeReply(body, names);
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(r.value->id, 3);
  EXPECT_EQ(r.value->types, (std::vector<FieldType>{FieldType::Double, FieldType::Int32}));
}

TEST(RtdeCodec, DataPackageRoundTripAndSplitStream) {
  const Recipe recipe = driverOutputRecipe();
  std::vector<FieldValue> values(6);
  values[0].reals[0] = 3.25;
  values[1].reals = {0.1, -0.2, 0.3, 1.0, -2.0, 3.0};
  values[2].integer = 7;
  values[3].integer = -1;
  values[4].integer = 0x404;
  values[5].integer = 4;
  const Bytes packet = encodeDataPackage(1, recipe.types, values);
  ASSERT_EQ(packet.size(), 3u + 1 + 8 + 48 + 16);
  // Fed one byte at a time: exactly one packet comes out, at the last byte.
  PacketSplitter splitter;
  int complete = 0;
  Bytes got;
  for (std::size_t i = 0; i < packet.size(); ++i) {
    splitter.push(ByteSpan(&packet[i], 1));
    if (Parsed<Bytes> p = splitter.next())
      ++complete, got = *p.value;
    else
      EXPECT_TRUE(splitter.needsMore()) << i << ": " << p.error;
  }
  EXPECT_EQ(complete, 1);
  Parsed<DataPackage> d = parseDataPackage(ByteSpan(got).subspan(3), recipe);
  ASSERT_TRUE(d) << d.error;
  EXPECT_DOUBLE_EQ(d.value->values[0].reals[0], 3.25);
  EXPECT_DOUBLE_EQ(d.value->values[1].reals[1], -0.2);
  EXPECT_DOUBLE_EQ(d.value->values[1].reals[5], 3.0);
  EXPECT_EQ(d.value->values[3].integer, -1);  // INT32 sign kept
  EXPECT_EQ(d.value->values[4].integer, 0x404);
}

TEST(RtdeCorpus, EveryMalformedCaseIsRejectedAndCounted) {
  std::ifstream manifest(std::string(UR_CORPUS_DIR) + "/expected.txt");
  ASSERT_TRUE(manifest) << UR_CORPUS_DIR;
  std::string line;
  int cases = 0, malformed = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string file;
    int packets, data, text, rejected, broken;
    ASSERT_TRUE(in >> file >> packets >> data >> text >> rejected >> broken) << line;
    const Bytes bytes = readBytes(std::string(UR_CORPUS_DIR) + "/" + file);
    ASSERT_FALSE(bytes.empty()) << file;
    // An exact-size copy on the heap, so that ASan catches any read past its end.
    const std::unique_ptr<std::uint8_t[]> exact(new std::uint8_t[bytes.size()]);
    std::copy(bytes.begin(), bytes.end(), exact.get());
    const StreamSummary s =
        decodeControllerStream(ByteSpan(exact.get(), bytes.size()), driverOutputRecipe());
    EXPECT_EQ(s.packets, packets) << file << ": " << s.first_error;
    EXPECT_EQ(s.data, data) << file;
    EXPECT_EQ(s.text, text) << file;
    EXPECT_EQ(s.rejected, rejected) << file << ": " << s.first_error;
    EXPECT_EQ(s.broken, broken != 0) << file << ": " << s.first_error;
    if (rejected || broken) {
      ++malformed;
      EXPECT_FALSE(s.first_error.empty()) << file;
    }
    ++cases;
  }
  EXPECT_EQ(cases, 22);
  EXPECT_EQ(malformed, 18);
}

TEST(RtdeCorpus, EveryTruncationOfAValidStreamIsSafe) {
  // Every prefix of a valid stream: complete packets decode, the rest waits for more bytes.
  std::vector<FieldValue> values(6);
  const Bytes one = encodeDataPackage(1, driverOutputRecipe().types, values);
  Bytes stream = one;
  stream.insert(stream.end(), one.begin(), one.end());
  for (std::size_t n = 0; n <= stream.size(); ++n) {
    const std::unique_ptr<std::uint8_t[]> exact(new std::uint8_t[n + 1]);
    std::copy(stream.begin(), stream.begin() + n, exact.get());
    const StreamSummary s = decodeControllerStream(ByteSpan(exact.get(), n), driverOutputRecipe());
    EXPECT_EQ(s.data, static_cast<int>(n / one.size())) << n;
    EXPECT_EQ(s.rejected, 0) << n;
    EXPECT_FALSE(s.broken) << n;
  }
}

}  // namespace
}  // namespace softafford::ur
