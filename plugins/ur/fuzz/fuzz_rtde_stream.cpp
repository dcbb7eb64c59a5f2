// libFuzzer target: the RTDE decoders on arbitrary bytes. Each input is decoded as a whole
// controller->client stream with the driver's output recipe (decodeControllerStream: framing,
// data packages, text messages), and its bytes are also handed to every body decoder (the
// handshake replies, recipes, setup requests, name lists) and to a data package of a recipe
// of every field type. The decoders must accept or reject without reading past the input
// (AddressSanitizer), overflowing (UBSan) or crashing, and their counts must add up.
// Build: -DSOFTAFFORD_FUZZ=ON with clang (scripts/fuzz rtde_stream); seeds:
// plugins/ur/tests/corpus/rtde.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "rtde_protocol.hpp"

namespace {

using namespace softafford::ur;

const Recipe kDriverOutput{1,
                           {FieldType::Double, FieldType::Vector6d, FieldType::Int32,
                            FieldType::Int32, FieldType::Uint32, FieldType::Uint32}};
const Recipe kEveryType{2,
                        {FieldType::Bool, FieldType::Uint8, FieldType::Uint32, FieldType::Int32,
                         FieldType::Uint64, FieldType::Double, FieldType::Vector3d,
                         FieldType::Vector6d, FieldType::Vector6i32, FieldType::Vector6u32}};

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ByteSpan bytes(data, size);
  const StreamSummary s = decodeControllerStream(bytes, kDriverOutput);
  // Every complete packet is counted once: decoded as data or text, rejected, or another type.
  check(s.data + s.text + s.rejected <= s.packets);
  check(static_cast<std::size_t>(s.packets) * rtde::kHeaderSize <= size);
  check(s.rejected == 0 || !s.first_error.empty() || s.broken);

  (void)parseProtocolVersionReply(bytes);
  (void)parseControllerVersion(bytes);
  (void)parseRecipeReply(bytes, {"timestamp", "actual_TCP_pose", "robot_mode"});
  (void)parseAcceptedReply(bytes);
  (void)parseTextMessage(bytes);
  (void)parseOutputSetupRequest(bytes);
  (void)parseInputSetupRequest(bytes);
  (void)parseNameList(bytes);
  if (const Parsed<DataPackage> package = parseDataPackage(bytes, kEveryType)) {
    // Accepted: exactly the recipe's size, one value per field.
    check(package.value->values.size() == kEveryType.types.size());
  }
  return 0;
}
