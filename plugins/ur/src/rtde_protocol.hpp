// RTDE wire format (protocol v2): pure encoders and bounds-checked decoders over byte spans.
//
// Every packet is big-endian: u16 size (including the 3-byte header), u8 type, body.
// Nothing here does I/O, so the decoders can be fuzzed and replayed from a corpus. Every
// decoder checks every length against the bytes it was given and returns an error string
// instead of reading past the end; none of them throws.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace softafford::ur {

using Bytes = std::vector<std::uint8_t>;
using ByteSpan = std::span<const std::uint8_t>;

namespace rtde {
inline constexpr std::uint8_t kProtocolVersion = 'V';    // 86
inline constexpr std::uint8_t kControllerVersion = 'v';  // 118
inline constexpr std::uint8_t kTextMessage = 'M';        // 77
inline constexpr std::uint8_t kDataPackage = 'U';        // 85
inline constexpr std::uint8_t kOutputSetup = 'O';        // 79
inline constexpr std::uint8_t kInputSetup = 'I';         // 73
inline constexpr std::uint8_t kStart = 'S';              // 83
inline constexpr std::uint8_t kPause = 'P';              // 80
inline constexpr std::size_t kHeaderSize = 3;
/// Largest packet this client accepts (a v2 setup reply with long type lists fits easily).
inline constexpr std::size_t kMaxPacketSize = 8192;
}  // namespace rtde

/// RTDE field types and their sizes on the wire (bytes).
enum class FieldType {
  Bool,
  Uint8,
  Uint32,
  Int32,
  Uint64,
  Double,
  Vector3d,
  Vector6d,
  Vector6i32,
  Vector6u32
};
std::optional<FieldType> fieldTypeFromName(const std::string& name);
const char* fieldTypeName(FieldType type);
std::size_t fieldTypeSize(FieldType type);

/// One decoded field: integers (all integer and bool types) or doubles (1, 3 or 6 of them).
struct FieldValue {
  FieldType type = FieldType::Double;
  std::int64_t integer = 0;            ///< Bool, Uint8, Uint32, Int32, Uint64 (Uint64 wraps)
  std::array<double, 6> reals{};       ///< Double (reals[0]), Vector3d, Vector6d
  std::array<std::int64_t, 6> ints{};  ///< Vector6i32, Vector6u32
};

/// A value or the reason it was rejected.
template <class T>
struct Parsed {
  std::optional<T> value;
  std::string error;  ///< set when !value
  explicit operator bool() const { return value.has_value(); }
};

struct PacketHeader {
  std::uint16_t size = 0;  ///< whole packet, bytes (>= 3)
  std::uint8_t type = 0;
};

/// Header of the packet starting at `bytes` (needs 3 bytes). Rejects sizes below 3 and above
/// rtde::kMaxPacketSize (a desynchronised or hostile stream).
Parsed<PacketHeader> parsePacketHeader(ByteSpan bytes);

/// Splits a byte stream into packets. push() appends received bytes; next() returns the next
/// complete packet (header included), nothing if more bytes are needed, or an error once the
/// stream is broken (a bad header: the stream cannot be resynchronised).
class PacketSplitter {
 public:
  void push(ByteSpan bytes);
  Parsed<Bytes> next();
  bool needsMore() const { return need_more_; }
  std::size_t buffered() const { return buffer_.size() - start_; }

 private:
  Bytes buffer_;
  std::size_t start_ = 0;
  bool need_more_ = true;
};

// Encoders (client -> controller). Each returns a whole packet, header included.
Bytes encodePacket(std::uint8_t type, ByteSpan body);
Bytes encodeProtocolVersionRequest(std::uint16_t version);
Bytes encodeOutputSetup(double frequency_hz, const std::vector<std::string>& names);
Bytes encodeInputSetup(const std::vector<std::string>& names);
/// An input data package: recipe id then the values in recipe order (types from `types`;
/// integer types take FieldValue::integer, Double takes reals[0]).
Bytes encodeDataPackage(std::uint8_t recipe_id, const std::vector<FieldType>& types,
                        const std::vector<FieldValue>& values);

// Decoders (controller -> client). `body` is the packet without its 3-byte header.
/// V reply: accepted?
Parsed<bool> parseProtocolVersionReply(ByteSpan body);
struct ControllerVersion {
  std::uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
};
Parsed<ControllerVersion> parseControllerVersion(ByteSpan body);
/// O or I reply: recipe id and the field types, one per requested name. NOT_FOUND, IN_USE, an
/// unknown type word or a count different from `expected_fields` is an error naming the field.
struct Recipe {
  std::uint8_t id = 0;
  std::vector<FieldType> types;
};
Parsed<Recipe> parseRecipeReply(ByteSpan body, const std::vector<std::string>& names);
/// S or P reply: accepted?
Parsed<bool> parseAcceptedReply(ByteSpan body);
/// U (output) package: recipe id and the values. The body must be exactly the recipe's size.
struct DataPackage {
  std::uint8_t recipe_id = 0;
  std::vector<FieldValue> values;
};
Parsed<DataPackage> parseDataPackage(ByteSpan body, const Recipe& recipe);
/// M (v2): message, source, level (0 exception, 1 error, 2 warning, 3 info).
struct TextMessage {
  std::string message, source;
  int level = 3;
};
Parsed<TextMessage> parseTextMessage(ByteSpan body);

// The same decoders on the server side (used by the fake controller and by tests).
/// O request: frequency and names. I request: names (frequency left 0).
struct SetupRequest {
  double frequency_hz = 0.0;
  std::vector<std::string> names;
};
Parsed<SetupRequest> parseOutputSetupRequest(ByteSpan body);
Parsed<SetupRequest> parseInputSetupRequest(ByteSpan body);
/// Comma-separated ASCII list (no spaces, no NUL) -> names; empty entries are an error.
Parsed<std::vector<std::string>> parseNameList(ByteSpan text);

}  // namespace softafford::ur

namespace softafford::ur {
/// What decoding a whole controller->client byte stream found (the fuzzing entry point):
/// packets split, data packages decoded against `output`, text messages decoded.
struct StreamSummary {
  int packets = 0;      ///< complete packets
  int data = 0;         ///< valid data packages
  int text = 0;         ///< valid text messages
  int rejected = 0;     ///< packets a decoder rejected
  bool broken = false;  ///< a bad header ended the stream
  std::string first_error;
};
StreamSummary decodeControllerStream(ByteSpan bytes, const Recipe& output);
}  // namespace softafford::ur
