// libFuzzer target: the QTM RT packet and label parsers on arbitrary bytes. Each input is
// parsed as a header, as a whole Data packet and as the text of a 3D-parameters reply; the
// parsers must reject or accept without reading past the input (AddressSanitizer) or
// crashing. Build: -DSOFTAFFORD_FUZZ=ON with clang (see ../CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "qtm_labels.hpp"
#include "qtm_packet.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softafford::qualisys;
  const std::span<const std::uint8_t> bytes(data, size);
  PacketHeader header;
  (void)parseHeader(bytes, header);
  DataFrame frame;
  if (!parseDataPacket(bytes, frame)) {
    // Accepted: the markers must lie inside the input (12 bytes each at least; unlabelled
    // ones 16).
    if (frame.has_3d && frame.markers.size() * 12 > size) __builtin_trap();
    if (frame.has_3d_no_labels && frame.unlabelled.size() * 16 > size) __builtin_trap();
  }
  (void)bodyText(bytes);
  (void)parseEventBody(bytes);
  std::string error;
  (void)parse3DLabels(std::string_view(reinterpret_cast<const char*>(data), size), error, 100);
  return 0;
}
