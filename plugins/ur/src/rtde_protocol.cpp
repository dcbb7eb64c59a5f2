#include "rtde_protocol.hpp"

#include <bit>
#include <cstring>

namespace softafford::ur {
namespace {

struct TypeInfo {
  FieldType type;
  const char* name;
  std::size_t size;
};
constexpr TypeInfo kTypes[] = {{FieldType::Bool, "BOOL", 1},
                               {FieldType::Uint8, "UINT8", 1},
                               {FieldType::Uint32, "UINT32", 4},
                               {FieldType::Int32, "INT32", 4},
                               {FieldType::Uint64, "UINT64", 8},
                               {FieldType::Double, "DOUBLE", 8},
                               {FieldType::Vector3d, "VECTOR3D", 24},
                               {FieldType::Vector6d, "VECTOR6D", 48},
                               {FieldType::Vector6i32, "VECTOR6INT32", 24},
                               {FieldType::Vector6u32, "VECTOR6UINT32", 24}};

/// Big-endian reads that never pass the end: each returns false (and reads nothing) when
/// fewer bytes remain than asked for.
class Reader {
 public:
  explicit Reader(ByteSpan bytes) : bytes_(bytes) {}
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool u8(std::uint8_t& out) {
    if (remaining() < 1) return false;
    out = bytes_[pos_++];
    return true;
  }
  bool u16(std::uint16_t& out) {
    std::uint64_t v;
    if (!uint(2, v)) return false;
    out = static_cast<std::uint16_t>(v);
    return true;
  }
  bool u32(std::uint32_t& out) {
    std::uint64_t v;
    if (!uint(4, v)) return false;
    out = static_cast<std::uint32_t>(v);
    return true;
  }
  bool u64(std::uint64_t& out) { return uint(8, out); }
  bool f64(double& out) {
    std::uint64_t v;
    if (!uint(8, v)) return false;
    out = std::bit_cast<double>(v);
    return true;
  }
  bool text(std::size_t n, std::string& out) {
    if (remaining() < n) return false;
    out.assign(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return true;
  }
  ByteSpan rest() const { return bytes_.subspan(pos_); }

 private:
  bool uint(std::size_t n, std::uint64_t& out) {
    if (remaining() < n) return false;
    out = 0;
    for (std::size_t i = 0; i < n; ++i) out = (out << 8) | bytes_[pos_ + i];
    pos_ += n;
    return true;
  }
  ByteSpan bytes_;
  std::size_t pos_ = 0;
};

void putUint(Bytes& out, std::uint64_t v, int n) {
  for (int i = n - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void putDouble(Bytes& out, double x) {
  putUint(out, std::bit_cast<std::uint64_t>(x), 8);
}
Bytes joinNames(const std::vector<std::string>& names) {
  Bytes out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out.push_back(',');
    out.insert(out.end(), names[i].begin(), names[i].end());
  }
  return out;
}

template <class T>
Parsed<T> fail(std::string why) {
  Parsed<T> p;
  p.error = std::move(why);
  return p;
}
template <class T>
Parsed<T> ok(T value) {
  Parsed<T> p;
  p.value = std::move(value);
  return p;
}
std::string sizeError(const char* what, std::size_t got, std::size_t expected) {
  return std::string(what) + ": body of " + std::to_string(got) + " bytes, expected " +
         std::to_string(expected);
}

}  // namespace

std::optional<FieldType> fieldTypeFromName(const std::string& name) {
  for (const auto& t : kTypes)
    if (name == t.name) return t.type;
  return std::nullopt;
}
const char* fieldTypeName(FieldType type) {
  for (const auto& t : kTypes)
    if (t.type == type) return t.name;
  return "?";
}
std::size_t fieldTypeSize(FieldType type) {
  for (const auto& t : kTypes)
    if (t.type == type) return t.size;
  return 0;
}

Parsed<PacketHeader> parsePacketHeader(ByteSpan bytes) {
  Reader r(bytes);
  PacketHeader h;
  if (!r.u16(h.size) || !r.u8(h.type))
    return fail<PacketHeader>("short RTDE header: " + std::to_string(bytes.size()) + " bytes");
  if (h.size < rtde::kHeaderSize)
    return fail<PacketHeader>("RTDE packet size " + std::to_string(h.size) +
                              " is smaller than its 3-byte header");
  if (h.size > rtde::kMaxPacketSize)
    return fail<PacketHeader>("oversized RTDE packet: " + std::to_string(h.size) +
                              " bytes (limit " + std::to_string(rtde::kMaxPacketSize) + ")");
  return ok(h);
}

void PacketSplitter::push(ByteSpan bytes) {
  if (start_ > 0 && start_ == buffer_.size()) buffer_.clear(), start_ = 0;
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

Parsed<Bytes> PacketSplitter::next() {
  need_more_ = true;
  const std::size_t available = buffer_.size() - start_;
  if (available < rtde::kHeaderSize) return {};
  const ByteSpan view(buffer_.data() + start_, available);
  Parsed<PacketHeader> header = parsePacketHeader(view);
  if (!header) {
    need_more_ = false;
    return fail<Bytes>(header.error);
  }
  if (available < header.value->size) return {};
  Bytes packet(view.begin(), view.begin() + header.value->size);
  start_ += header.value->size;
  if (start_ > 65536) {  // compact now and then
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  need_more_ = false;
  return ok(std::move(packet));
}

Bytes encodePacket(std::uint8_t type, ByteSpan body) {
  Bytes out;
  putUint(out, rtde::kHeaderSize + body.size(), 2);
  out.push_back(type);
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

Bytes encodeProtocolVersionRequest(std::uint16_t version) {
  Bytes body;
  putUint(body, version, 2);
  return encodePacket(rtde::kProtocolVersion, body);
}

Bytes encodeOutputSetup(double frequency_hz, const std::vector<std::string>& names) {
  Bytes body;
  putDouble(body, frequency_hz);
  const Bytes list = joinNames(names);
  body.insert(body.end(), list.begin(), list.end());
  return encodePacket(rtde::kOutputSetup, body);
}

Bytes encodeInputSetup(const std::vector<std::string>& names) {
  return encodePacket(rtde::kInputSetup, joinNames(names));
}

Bytes encodeDataPackage(std::uint8_t recipe_id, const std::vector<FieldType>& types,
                        const std::vector<FieldValue>& values) {
  Bytes body{recipe_id};
  for (std::size_t i = 0; i < types.size() && i < values.size(); ++i) {
    const FieldValue& v = values[i];
    switch (types[i]) {
      case FieldType::Bool:
      case FieldType::Uint8:
        putUint(body, static_cast<std::uint64_t>(v.integer), 1);
        break;
      case FieldType::Uint32:
      case FieldType::Int32:
        putUint(body, static_cast<std::uint64_t>(v.integer), 4);
        break;
      case FieldType::Uint64:
        putUint(body, static_cast<std::uint64_t>(v.integer), 8);
        break;
      case FieldType::Double:
        putDouble(body, v.reals[0]);
        break;
      case FieldType::Vector3d:
        for (int k = 0; k < 3; ++k) putDouble(body, v.reals[k]);
        break;
      case FieldType::Vector6d:
        for (int k = 0; k < 6; ++k) putDouble(body, v.reals[k]);
        break;
      case FieldType::Vector6i32:
      case FieldType::Vector6u32:
        for (int k = 0; k < 6; ++k) putUint(body, static_cast<std::uint64_t>(v.ints[k]), 4);
        break;
    }
  }
  return encodePacket(rtde::kDataPackage, body);
}

Parsed<bool> parseProtocolVersionReply(ByteSpan body) {
  return parseAcceptedReply(body);
}

Parsed<bool> parseAcceptedReply(ByteSpan body) {
  if (body.size() != 1) return fail<bool>(sizeError("RTDE accepted reply", body.size(), 1));
  return ok(body[0] != 0);
}

Parsed<ControllerVersion> parseControllerVersion(ByteSpan body) {
  if (body.size() != 16)
    return fail<ControllerVersion>(sizeError("RTDE controller version", body.size(), 16));
  Reader r(body);
  ControllerVersion v;
  r.u32(v.major), r.u32(v.minor), r.u32(v.bugfix), r.u32(v.build);
  return ok(v);
}

Parsed<std::vector<std::string>> parseNameList(ByteSpan text) {
  std::vector<std::string> names;
  std::string current;
  for (std::uint8_t c : text) {
    if (c == ',') {
      if (current.empty()) return fail<std::vector<std::string>>("empty entry in an RTDE list");
      names.push_back(std::move(current));
      current.clear();
    } else if (c < 0x21 || c > 0x7e) {
      return fail<std::vector<std::string>>("non-printable byte " + std::to_string(c) +
                                            " in an RTDE list");
    } else {
      current.push_back(static_cast<char>(c));
    }
  }
  if (current.empty()) return fail<std::vector<std::string>>("empty entry in an RTDE list");
  names.push_back(std::move(current));
  return ok(std::move(names));
}

Parsed<Recipe> parseRecipeReply(ByteSpan body, const std::vector<std::string>& names) {
  Reader r(body);
  Recipe recipe;
  if (!r.u8(recipe.id)) return fail<Recipe>("RTDE setup reply without a recipe id");
  Parsed<std::vector<std::string>> words = parseNameList(r.rest());
  if (!words) return fail<Recipe>("RTDE setup reply: " + words.error);
  if (words.value->size() != names.size())
    return fail<Recipe>("RTDE setup reply lists " + std::to_string(words.value->size()) +
                        " types for " + std::to_string(names.size()) + " fields");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& word = (*words.value)[i];
    if (word == "NOT_FOUND")
      return fail<Recipe>("the controller does not know RTDE field " + names[i] + " (NOT_FOUND)");
    if (word == "IN_USE")
      return fail<Recipe>("RTDE input " + names[i] +
                          " is owned by another client or a fieldbus (IN_USE)");
    std::optional<FieldType> type = fieldTypeFromName(word);
    if (!type) return fail<Recipe>("unknown RTDE type " + word + " for field " + names[i]);
    recipe.types.push_back(*type);
  }
  if (recipe.id == 0) return fail<Recipe>("RTDE setup reply with recipe id 0 (setup refused)");
  return ok(std::move(recipe));
}

Parsed<DataPackage> parseDataPackage(ByteSpan body, const Recipe& recipe) {
  std::size_t expected = 1;
  for (FieldType t : recipe.types) expected += fieldTypeSize(t);
  if (body.size() != expected)
    return fail<DataPackage>(sizeError("RTDE data package", body.size(), expected));
  Reader r(body);
  DataPackage package;
  r.u8(package.recipe_id);
  if (package.recipe_id != recipe.id)
    return fail<DataPackage>("RTDE data package for recipe " + std::to_string(package.recipe_id) +
                             ", expected " + std::to_string(recipe.id));
  for (FieldType t : recipe.types) {
    FieldValue v;
    v.type = t;
    std::uint8_t u8 = 0;
    std::uint32_t u32 = 0;
    std::uint64_t u64 = 0;
    switch (t) {
      case FieldType::Bool:
      case FieldType::Uint8:
        r.u8(u8), v.integer = u8;
        break;
      case FieldType::Uint32:
        r.u32(u32), v.integer = u32;
        break;
      case FieldType::Int32:
        r.u32(u32), v.integer = static_cast<std::int32_t>(u32);
        break;
      case FieldType::Uint64:
        r.u64(u64), v.integer = static_cast<std::int64_t>(u64);
        break;
      case FieldType::Double:
        r.f64(v.reals[0]);
        break;
      case FieldType::Vector3d:
        for (int k = 0; k < 3; ++k) r.f64(v.reals[k]);
        break;
      case FieldType::Vector6d:
        for (int k = 0; k < 6; ++k) r.f64(v.reals[k]);
        break;
      case FieldType::Vector6i32:
        for (int k = 0; k < 6; ++k) r.u32(u32), v.ints[k] = static_cast<std::int32_t>(u32);
        break;
      case FieldType::Vector6u32:
        for (int k = 0; k < 6; ++k) r.u32(u32), v.ints[k] = u32;
        break;
    }
    package.values.push_back(v);
  }
  return ok(std::move(package));
}

Parsed<TextMessage> parseTextMessage(ByteSpan body) {
  Reader r(body);
  TextMessage m;
  std::uint8_t n = 0, level = 0;
  if (!r.u8(n) || !r.text(n, m.message) || !r.u8(n) || !r.text(n, m.source) || !r.u8(level))
    return fail<TextMessage>("short RTDE text message (" + std::to_string(body.size()) + " bytes)");
  if (r.remaining() != 0)
    return fail<TextMessage>("RTDE text message with " + std::to_string(r.remaining()) +
                             " trailing bytes");
  m.level = level;
  return ok(std::move(m));
}

Parsed<SetupRequest> parseOutputSetupRequest(ByteSpan body) {
  Reader r(body);
  SetupRequest request;
  if (!r.f64(request.frequency_hz)) return fail<SetupRequest>("short RTDE output setup");
  Parsed<std::vector<std::string>> names = parseNameList(r.rest());
  if (!names) return fail<SetupRequest>("RTDE output setup: " + names.error);
  request.names = std::move(*names.value);
  return ok(std::move(request));
}

Parsed<SetupRequest> parseInputSetupRequest(ByteSpan body) {
  Parsed<std::vector<std::string>> names = parseNameList(body);
  if (!names) return fail<SetupRequest>("RTDE input setup: " + names.error);
  SetupRequest request;
  request.names = std::move(*names.value);
  return ok(std::move(request));
}

}  // namespace softafford::ur

namespace softafford::ur {

StreamSummary decodeControllerStream(ByteSpan bytes, const Recipe& output) {
  StreamSummary summary;
  PacketSplitter splitter;
  splitter.push(bytes);
  auto reject = [&](const std::string& error) {
    ++summary.rejected;
    if (summary.first_error.empty()) summary.first_error = error;
  };
  for (;;) {
    Parsed<Bytes> packet = splitter.next();
    if (!packet) {
      if (!splitter.needsMore()) {
        summary.broken = true;
        if (summary.first_error.empty()) summary.first_error = packet.error;
      }
      break;
    }
    ++summary.packets;
    const Bytes& p = *packet.value;
    const ByteSpan body(p.data() + rtde::kHeaderSize, p.size() - rtde::kHeaderSize);
    if (p[2] == rtde::kDataPackage) {
      Parsed<DataPackage> data = parseDataPackage(body, output);
      data ? ++summary.data : (reject(data.error), 0);
    } else if (p[2] == rtde::kTextMessage) {
      Parsed<TextMessage> text = parseTextMessage(body);
      text ? ++summary.text : (reject(text.error), 0);
    } else if (p[2] == rtde::kControllerVersion) {
      if (Parsed<ControllerVersion> v = parseControllerVersion(body); !v) reject(v.error);
    } else if (p[2] == rtde::kOutputSetup || p[2] == rtde::kInputSetup) {
      // names unknown here: check the list syntax only
      if (body.empty())
        reject("empty setup reply");
      else if (Parsed<std::vector<std::string>> l = parseNameList(body.subspan(1)); !l)
        reject(l.error);
    } else if (p[2] == rtde::kProtocolVersion || p[2] == rtde::kStart || p[2] == rtde::kPause) {
      if (Parsed<bool> a = parseAcceptedReply(body); !a) reject(a.error);
    } else {
      reject("unknown RTDE packet type " + std::to_string(p[2]));
    }
  }
  return summary;
}

}  // namespace softafford::ur
