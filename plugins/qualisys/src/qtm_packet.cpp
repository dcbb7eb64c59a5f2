// Bounds-checked QTM RT packet parsing (see qtm_packet.hpp). A small cursor over the span
// refuses every read that would cross its end.
#include "qtm_packet.hpp"

#include <cstring>

namespace softafford::qualisys {
namespace {

class Cursor {
 public:
  Cursor(std::span<const std::uint8_t> bytes, std::size_t offset) : bytes_(bytes), pos_(offset) {}
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return pos_ <= bytes_.size() ? bytes_.size() - pos_ : 0; }
  bool u16(std::uint16_t& v) { return read(v); }
  bool u32(std::uint32_t& v) { return read(v); }
  bool i64(std::int64_t& v) { return read(v); }
  bool f32(float& v) { return read(v); }
  bool skip(std::size_t n) {
    if (n > remaining()) return false;
    pos_ += n;
    return true;
  }

 private:
  // Little-endian decoding byte by byte: independent of the host's byte order.
  template <class T>
  bool read(T& v) {
    if (sizeof(T) > remaining()) return false;
    std::uint64_t raw = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      raw |= static_cast<std::uint64_t>(bytes_[pos_ + i]) << (8 * i);
    if constexpr (sizeof(T) == 8) {
      std::memcpy(&v, &raw, 8);
    } else if constexpr (sizeof(T) == 4) {
      const auto r32 = static_cast<std::uint32_t>(raw);
      std::memcpy(&v, &r32, 4);
    } else {
      const auto r16 = static_cast<std::uint16_t>(raw);
      std::memcpy(&v, &r16, 2);
    }
    pos_ += sizeof(T);
    return true;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_;
};

constexpr std::uint32_t kComponent3D = 1;
constexpr std::uint32_t kComponent3DRes = 9;
constexpr std::uint32_t kComponent3DNoLabels = 2;
constexpr std::uint32_t kComponent3DNoLabelsRes = 10;
constexpr std::size_t kComponentHeader = 8;  // u32 size, u32 type
constexpr std::size_t k3DHeader = 8;         // u32 count, u16 drop rate, u16 out-of-sync

std::string str(const char* what, std::size_t value) {
  return std::string(what) + " " + std::to_string(value);
}

bool isLabelled(std::uint32_t type) {
  return type == kComponent3D || type == kComponent3DRes;
}
bool isUnlabelled(std::uint32_t type) {
  return type == kComponent3DNoLabels || type == kComponent3DNoLabelsRes;
}

// One 3D-family component (header included): the labelled list into out.markers, or the
// unlabelled one (with ids) into out.unlabelled.
std::optional<std::string> parse3D(std::span<const std::uint8_t> comp, std::uint32_t type,
                                   DataFrame& out, const ParseLimits& limits) {
  const bool labelled = isLabelled(type);
  const char* name = labelled ? "3D" : "3DNoLabels";
  Cursor c(comp, kComponentHeader);
  std::uint32_t count = 0;
  std::uint16_t drop_rate = 0, out_of_sync = 0;
  if (!c.u32(count) || !c.u16(drop_rate) || !c.u16(out_of_sync))
    return std::string(name) + str(" component shorter than its header:", comp.size());
  if (count > limits.max_markers)
    return std::string(name) + str(" marker count", count) + " exceeds the limit " +
           std::to_string(limits.max_markers);
  // 3D: x y z; 3DRes: + residual; 3DNoLabels: x y z id; 3DNoLabelsRes: + residual.
  const std::size_t per_marker = type == kComponent3D              ? 12
                                 : type == kComponent3DNoLabelsRes ? 20
                                                                   : 16;
  const std::size_t need = static_cast<std::size_t>(count) * per_marker;  // no overflow: bounded
  if (need > c.remaining())
    return std::string(name) + str(" component of", comp.size()) + " bytes cannot hold " +
           std::to_string(count) + " markers of " + std::to_string(per_marker) + " bytes";
  if (labelled) {
    out.drop_rate_2d = drop_rate;
    out.out_of_sync_rate = out_of_sync;
    out.markers.resize(count);
    for (auto& m : out.markers) {
      c.f32(m.x);
      c.f32(m.y);
      c.f32(m.z);
      if (per_marker == 16) c.skip(4);  // residual
    }
    out.has_3d = true;
  } else {
    out.unlabelled.resize(count);
    for (auto& m : out.unlabelled) {
      c.f32(m.x);
      c.f32(m.y);
      c.f32(m.z);
      c.u32(m.id);
      if (per_marker == 20) c.skip(4);  // residual
    }
    out.has_3d_no_labels = true;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> parseHeader(std::span<const std::uint8_t> bytes, PacketHeader& out,
                                       const ParseLimits& limits) {
  Cursor c(bytes, 0);
  if (!c.u32(out.size) || !c.u32(out.type))
    return str("packet header needs 8 bytes, got", bytes.size());
  if (out.size < kHeaderSize) return str("packet size field smaller than its header:", out.size);
  if (out.size > limits.max_packet_size)
    return str("packet size", out.size) + " exceeds the limit " +
           std::to_string(limits.max_packet_size);
  return std::nullopt;
}

std::optional<std::string> parseDataPacket(std::span<const std::uint8_t> bytes, DataFrame& out,
                                           const ParseLimits& limits) {
  PacketHeader header;
  if (auto error = parseHeader(bytes, header, limits)) return error;
  if (header.type != static_cast<std::uint32_t>(PacketType::Data))
    return str("not a Data packet: type", header.type);
  if (header.size != bytes.size())
    return str("packet size field", header.size) + " differs from the " +
           std::to_string(bytes.size()) + " bytes received";
  Cursor c(bytes, kHeaderSize);
  std::uint32_t components = 0;
  if (!c.i64(out.timestamp_us) || !c.u32(out.frame_number) || !c.u32(components))
    return str("Data packet shorter than its 24-byte header:", bytes.size());
  if (components > limits.max_components)
    return str("component count", components) + " exceeds the limit " +
           std::to_string(limits.max_components);
  out.has_3d = false;
  out.has_3d_no_labels = false;
  out.markers.clear();
  out.unlabelled.clear();
  for (std::uint32_t i = 0; i < components; ++i) {
    const std::size_t start = c.pos();
    std::uint32_t size = 0, type = 0;
    if (!c.u32(size) || !c.u32(type))
      return "component " + std::to_string(i) + " of " + std::to_string(components) +
             " starts past the end of the packet";
    if (size < kComponentHeader) return str("component size field smaller than its header:", size);
    if (size > bytes.size() - start)
      return str("component size", size) + " runs past the end of the packet (" +
             std::to_string(bytes.size() - start) + " bytes left)";
    if ((isLabelled(type) && !out.has_3d) || (isUnlabelled(type) && !out.has_3d_no_labels)) {
      if (size < kComponentHeader + k3DHeader)
        return str(isLabelled(type) ? "3D component shorter than its header:"
                                    : "3DNoLabels component shorter than its header:",
                   size);
      if (auto error = parse3D(bytes.subspan(start, size), type, out, limits)) return error;
    }
    c = Cursor(bytes, start + size);
  }
  return std::nullopt;
}

std::string bodyText(std::span<const std::uint8_t> body) {
  std::size_t n = 0;
  while (n < body.size() && body[n] != 0) ++n;
  return std::string(reinterpret_cast<const char*>(body.data()), n);
}

std::optional<int> parseEventBody(std::span<const std::uint8_t> body) {
  if (body.size() != 1) return std::nullopt;
  return static_cast<int>(body[0]);
}

std::vector<std::uint8_t> makeTextPacket(PacketType type, const std::string& text) {
  const std::uint32_t size = static_cast<std::uint32_t>(kHeaderSize + text.size() + 1);
  std::vector<std::uint8_t> out(size, 0);
  const auto t = static_cast<std::uint32_t>(type);
  for (int i = 0; i < 4; ++i) {
    out[i] = static_cast<std::uint8_t>(size >> (8 * i));
    out[4 + i] = static_cast<std::uint8_t>(t >> (8 * i));
  }
  std::memcpy(out.data() + kHeaderSize, text.data(), text.size());
  return out;
}

}  // namespace softafford::qualisys
