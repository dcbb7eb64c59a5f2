// The fake QTM RT server (see fake_qtm.hpp): POSIX sockets, one client at a time, poll()
// with short timeouts everywhere so that destruction is prompt.
#include "fake_qtm.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace softafford::fakes {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kError = 0, kCommand = 1, kXml = 2, kData = 3, kEvent = 6;

// Reads exactly n bytes within 5 s (a bound for a client that hangs mid-packet, far above the
// 0.33-0.38 s a loaded machine stalls a thread for); false on EOF, error or timeout.
bool readExactly(int fd, std::uint8_t* data, std::size_t n) {
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  std::size_t got = 0;
  while (got < n) {
    pollfd p{fd, POLLIN, 0};
    if (Clock::now() > deadline || ::poll(&p, 1, 20) < 0) return false;
    if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
    const ssize_t r = ::recv(fd, data + got, n - got, 0);
    if (r <= 0) return false;
    got += static_cast<std::size_t>(r);
  }
  return true;
}

std::vector<std::uint8_t> textBody(const std::string& text) {
  std::vector<std::uint8_t> body(text.begin(), text.end());
  body.push_back(0);
  return body;
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

}  // namespace

void putU16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  for (int i = 0; i < 2; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void putI64(std::vector<std::uint8_t>& out, std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}
void putF32(std::vector<std::uint8_t>& out, float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  putU32(out, u);
}

std::vector<std::uint8_t> qtmPacket(std::uint32_t type, const std::vector<std::uint8_t>& body) {
  std::vector<std::uint8_t> out;
  putU32(out, static_cast<std::uint32_t>(8 + body.size()));
  putU32(out, type);
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

namespace {
std::vector<std::uint8_t> component(std::uint32_t type, const std::vector<std::uint8_t>& body) {
  return qtmPacket(type, body);  // same layout: u32 size (with header), u32 type, body
}
// A 3D-family body: labelled (no ids: 12 bytes a marker) or unlabelled (`ids`, one per
// marker: 16 bytes a marker).
std::vector<std::uint8_t> markers3D(const std::vector<std::array<float, 3>>& markers,
                                    const std::vector<std::uint32_t>& ids) {
  std::vector<std::uint8_t> body;
  putU32(body, static_cast<std::uint32_t>(markers.size()));
  putU16(body, 0);
  putU16(body, 0);
  for (std::size_t k = 0; k < markers.size(); ++k) {
    for (float c : markers[k]) putF32(body, c);
    if (!ids.empty()) putU32(body, ids[k]);
  }
  return body;
}
std::vector<std::uint8_t> dataPacket(std::uint32_t frame, std::int64_t timestamp_us,
                                     const std::vector<std::vector<std::uint8_t>>& components) {
  std::vector<std::uint8_t> body;
  putI64(body, timestamp_us);
  putU32(body, frame);
  putU32(body, static_cast<std::uint32_t>(components.size()));
  for (const auto& c : components) body.insert(body.end(), c.begin(), c.end());
  return qtmPacket(kData, body);
}
}  // namespace

std::vector<std::uint8_t> qtmData3D(std::uint32_t frame, std::int64_t timestamp_us,
                                    const std::vector<std::array<float, 3>>& markers) {
  return dataPacket(frame, timestamp_us, {component(1, markers3D(markers, {}))});
}

FakeQtm::FakeQtm(FakeQtmOptions options)
    : options_(std::move(options)),
      occluded_(options_.labels.size(), false),
      positions_mm_(options_.positions_mm) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error("fake QTM: socket() failed");
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;  // ephemeral
  socklen_t len = sizeof(addr);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::listen(listen_fd_, 4) != 0 ||
      ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    ::close(listen_fd_);
    throw std::runtime_error("fake QTM: cannot listen on 127.0.0.1");
  }
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { run(); });
}

FakeQtm::~FakeQtm() {
  stop_ = true;
  thread_.join();
  ::close(listen_fd_);
}

void FakeQtm::setOccluded(int label, bool occluded) {
  std::lock_guard lock(mutex_);
  occluded_.at(static_cast<std::size_t>(label)) = occluded;
}
void FakeQtm::setPositions(std::vector<std::array<float, 3>> positions_mm) {
  std::lock_guard lock(mutex_);
  positions_mm_ = std::move(positions_mm);
}
void FakeQtm::setStalled(bool stalled) {
  std::lock_guard lock(mutex_);
  stalled_ = stalled;
}
void FakeQtm::stallAfter(std::uint64_t frames) {
  std::lock_guard lock(mutex_);
  stall_after_ = frames;
}
void FakeQtm::disconnectAfter(std::uint64_t frames) {
  std::lock_guard lock(mutex_);
  disconnect_at_ = frames_sent_ + frames;
}
void FakeQtm::inject(std::vector<std::uint8_t> raw) {
  std::lock_guard lock(mutex_);
  injected_.push_back(std::move(raw));
}
std::size_t FakeQtm::injectedPending() const {
  std::lock_guard lock(mutex_);
  return injected_.size();
}
std::vector<std::string> FakeQtm::commands() const {
  std::lock_guard lock(mutex_);
  return commands_;
}

bool FakeQtm::waitFor(const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (!condition()) {
    if (Clock::now() > deadline) return condition();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

void FakeQtm::run() {
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0 || !(p.revents & POLLIN)) continue;
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd < 0) continue;
    timeval tv{1, 0};  // a client that stops reading cannot block the fake for long
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof(tv));
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    ++connections_;
    serve(fd);
    ::close(fd);
  }
}

bool FakeQtm::sendPacket(int fd, const std::vector<std::uint8_t>& packet) {
  std::size_t sent = 0;
  // Split the header (first write: 3 bytes) when asked: clients must reassemble.
  const std::size_t first = options_.split_headers && packet.size() > 3 ? 3 : packet.size();
  for (std::size_t chunk : {first, packet.size() - first}) {
    std::size_t done = 0;
    while (done < chunk) {
      const ssize_t r = ::send(fd, packet.data() + sent + done, chunk - done, MSG_NOSIGNAL);
      if (r <= 0) return false;
      done += static_cast<std::size_t>(r);
    }
    sent += chunk;
  }
  return true;
}

bool FakeQtm::handle(int fd, const std::string& command, bool& streaming, double& rate) {
  {
    std::lock_guard lock(mutex_);
    commands_.push_back(command);
  }
  auto reply = [&](std::uint32_t type, const std::string& text) {
    if (options_.event_before_replies && !sendPacket(fd, qtmPacket(kEvent, {3}))) return false;
    return sendPacket(fd, qtmPacket(type, textBody(text)));
  };
  if (command.rfind("Version 1.", 0) == 0) {
    const int minor = std::atoi(command.c_str() + 10);
    if (minor > options_.max_version_minor) return reply(kError, "Version NOT supported");
    return reply(kCommand, "Version set to " + command.substr(8));
  }
  if (command == "GetState") {
    return sendPacket(fd, qtmPacket(kEvent, {4}));
  }
  if (command == "GetParameters 3D") {
    std::string xml = "<QTM_Parameters_Ver_1.28>\n<The_3D>\n<AxisUpwards>+Z</AxisUpwards>\n";
    xml += "<Labels>" + std::to_string(options_.labels.size()) + "</Labels>\n";
    for (const auto& label : options_.labels)
      xml += "<Label>\n  <Name>" + xmlEscape(label) +
             "</Name>\n  <RGBColor>255</RGBColor>\n  <Trajectory_Type>Measured</Trajectory_Type>\n"
             "</Label>\n";
    xml += "<Bones></Bones>\n</The_3D>\n</QTM_Parameters_Ver_1.28>";
    return reply(kXml, xml);
  }
  if (command == "StreamFrames Stop") {
    streaming = false;
    return true;  // no reply
  }
  if (command.rfind("StreamFrames ", 0) == 0) {
    const auto f = command.find("Frequency:");
    rate = f == std::string::npos ? 100.0 : std::atof(command.c_str() + f + 10);
    if (!(rate > 0)) return reply(kError, "Parse error");
    streaming = true;
    return true;  // success has no reply
  }
  return reply(kError, "Parse error");
}

std::vector<std::uint8_t> FakeQtm::frame() {
  std::vector<std::array<float, 3>> markers;
  {
    std::lock_guard lock(mutex_);
    markers = positions_mm_;
    for (std::size_t i = 0; i < markers.size() && i < occluded_.size(); ++i)
      if (occluded_[i]) markers[i].fill(std::numeric_limits<float>::quiet_NaN());
  }
  const auto n = static_cast<std::uint32_t>(frames_sent_.load());
  // An unlabelled component first (markers with ids): clients of 3D must skip it by its size.
  std::vector<std::array<float, 3>> unlabelled{{1.f, 2.f, 3.f}, {4.f, 5.f, 6.f}};
  std::vector<std::uint32_t> ids{1, 2};
  if (options_.unlabelled_positions) {
    unlabelled.clear();
    ids.clear();
    for (std::size_t k = 0; k < markers.size(); ++k) {
      const std::size_t i = (k + n) % markers.size();
      if (std::isnan(markers[i][0])) continue;  // QTM lists only the markers it sees
      unlabelled.push_back(markers[i]);
      ids.push_back(static_cast<std::uint32_t>(i + 1));
    }
    for (const auto& stray : options_.stray_mm) {
      unlabelled.push_back(stray);
      ids.push_back(static_cast<std::uint32_t>(100 + ids.size()));
    }
  }
  return dataPacket(
      n, static_cast<std::int64_t>(n) * 10000,
      {component(2, markers3D(unlabelled, ids)), component(1, markers3D(markers, {}))});
}

bool FakeQtm::receive(int fd, bool& streaming, double& rate) {
  std::uint8_t header[8];
  if (!readExactly(fd, header, 8)) return false;  // client closed
  std::uint32_t size = 0;
  for (int i = 0; i < 4; ++i) size |= static_cast<std::uint32_t>(header[i]) << (8 * i);
  if (size < 8 || size > (1u << 20)) return false;
  std::vector<std::uint8_t> body(size - 8);
  if (!body.empty() && !readExactly(fd, body.data(), body.size())) return false;
  std::string text(body.begin(), body.end());
  if (const auto nul = text.find('\0'); nul != std::string::npos) text.resize(nul);
  return handle(fd, text, streaming, rate);
}

// A client that sends its last command (StreamFrames Stop) and closes while frames are in
// flight resets the connection: the next send fails, but the command is already here and is
// recorded (seen at load 16: the stop never reached the fake's record).
void FakeQtm::drain(int fd, bool& streaming, double& rate) {
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0 || !(p.revents & POLLIN)) return;
    if (!receive(fd, streaming, rate)) return;
  }
}

void FakeQtm::serve(int fd) {
  if (!sendPacket(fd, qtmPacket(kCommand, textBody("QTM RT Interface connected")))) return;
  bool streaming = false;
  double rate = 100.0;
  auto next = Clock::now();
  while (!stop_) {
    const auto now = Clock::now();
    int wait_ms = 20;
    if (streaming) {
      const auto until = std::chrono::duration_cast<std::chrono::milliseconds>(next - now).count();
      wait_ms = static_cast<int>(std::max<long long>(0, std::min<long long>(20, until)));
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, wait_ms) < 0) return;
    if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
      if (!receive(fd, streaming, rate)) return;
      if (streaming && next < Clock::now()) next = Clock::now();
    }
    if (!streaming || Clock::now() < next) continue;
    next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
    std::vector<std::uint8_t> raw;
    bool stalled, disconnect;
    {
      std::lock_guard lock(mutex_);
      if (!injected_.empty()) {
        raw = std::move(injected_.front());
        injected_.pop_front();
      }
      stalled = stalled_ || frames_sent_ >= stall_after_;
      disconnect = frames_sent_ >= disconnect_at_;
      if (disconnect) disconnect_at_ = UINT64_MAX;
    }
    if (disconnect) return;
    if (!raw.empty()) {
      if (!sendPacket(fd, raw)) return drain(fd, streaming, rate);
      continue;
    }
    if (stalled) continue;
    if (!sendPacket(fd, frame())) return drain(fd, streaming, rate);
    ++frames_sent_;
  }
}

}  // namespace softafford::fakes
