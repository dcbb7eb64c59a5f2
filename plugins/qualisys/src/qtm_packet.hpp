// QTM RT packets (little-endian port, protocol >= 1.8): pure, bounds-checked parsers over a
// byte span. Nothing here touches a socket, so the fuzz targets and the corpus tests call
// these functions directly. Every length and count read from the bytes is checked against
// the span and against ParseLimits before it is used; a bad packet yields an error text and
// never a read past the span's end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace softafford::qualisys {

/// Packet types (protocols.md 1.2).
enum class PacketType : std::uint32_t {
  Error = 0,
  Command = 1,
  Xml = 2,
  Data = 3,
  NoMoreData = 4,
  C3dFile = 5,
  Event = 6,
  Discover = 7,
  QtmFile = 8,
};

constexpr std::size_t kHeaderSize = 8;  ///< u32 size (header included), u32 type

/// Bounds applied to every packet (the protocol itself has none).
struct ParseLimits {
  std::size_t max_packet_size = 1u << 20;  ///< bytes, header included
  std::uint32_t max_components = 64;       ///< components in one Data packet
  std::uint32_t max_markers = 10000;       ///< markers in one 3D component
};

struct PacketHeader {
  std::uint32_t size = 0;  ///< bytes, header included (>= 8)
  std::uint32_t type = 0;  ///< a PacketType value (unknown types are kept, not rejected)
};

/// One labelled 3D marker as sent: mm, QTM's global frame; NaN coordinates when occluded.
struct Marker3D {
  float x = 0.f, y = 0.f, z = 0.f;
};

/// One unlabelled 3D marker (3DNoLabels): mm, QTM's global frame, and QTM's id for it (a
/// trajectory id [U]). The list holds only the markers seen in the frame.
struct UnlabelledMarker {
  float x = 0.f, y = 0.f, z = 0.f;
  std::uint32_t id = 0;
};

/// The parts of a Data packet this client uses.
struct DataFrame {
  std::int64_t timestamp_us = 0;   ///< QTM's capture timestamp (microseconds)
  std::uint32_t frame_number = 0;  ///< QTM's frame counter
  bool has_3d = false;             ///< a 3D (or 3DRes) component was present
  std::uint16_t drop_rate_2d = 0;  ///< from the 3D component header
  std::uint16_t out_of_sync_rate = 0;
  std::vector<Marker3D> markers;  ///< labelled markers, in the order of the 3D labels
  bool has_3d_no_labels = false;  ///< a 3DNoLabels (or 3DNoLabelsRes) component was present
  std::vector<UnlabelledMarker> unlabelled;  ///< its markers, in QTM's order
};

/// Parses the 8-byte header at the start of `bytes`. nullopt on success, else the error
/// (short buffer, size < 8, size > limits.max_packet_size).
std::optional<std::string> parseHeader(std::span<const std::uint8_t> bytes, PacketHeader& out,
                                       const ParseLimits& limits = {});

/// Parses one whole Data packet (header included): the size field must equal bytes.size().
/// Reads the first 3D or 3DRes component and the first 3DNoLabels or 3DNoLabelsRes component,
/// and skips every other component by its size.
/// nullopt on success, else the error; `out` is unspecified after an error.
std::optional<std::string> parseDataPacket(std::span<const std::uint8_t> bytes, DataFrame& out,
                                           const ParseLimits& limits = {});

/// The text of a Command, Error or XML body: the bytes up to the first NUL (or all of them).
std::string bodyText(std::span<const std::uint8_t> body);

/// The event number of an Event body (1 byte), or nullopt when the body is not 1 byte.
std::optional<int> parseEventBody(std::span<const std::uint8_t> body);

/// Builds a client packet (type Command or Xml): text + NUL behind the header.
std::vector<std::uint8_t> makeTextPacket(PacketType type, const std::string& text);

}  // namespace softafford::qualisys
