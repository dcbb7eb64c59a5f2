#include "fake_ur_controller.hpp"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace softafford::fakes {
namespace {

std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

/// A listening socket on 127.0.0.1 with an ephemeral port.
int listenLoopback(int& port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error("fake ur: socket failed");
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 || listen(fd, 4) != 0)
    throw std::runtime_error("fake ur: bind/listen failed");
  socklen_t length = sizeof(address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  port = ntohs(address.sin_port);
  return fd;
}

/// Accepts one connection if one arrives within `timeout_ms`; -1 otherwise.
int acceptWithin(int listen_fd, int timeout_ms) {
  pollfd p{listen_fd, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0) return -1;
  return accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
}

bool sendAll(int fd, const ur::Bytes& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void putU32(ur::Bytes& out, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

/// The real type of an RTDE field name, or nullopt (NOT_FOUND).
std::optional<std::string> fieldType(const std::string& name) {
  static const std::pair<const char*, const char*> kFixed[] = {
      {"timestamp", "DOUBLE"},         {"actual_TCP_pose", "VECTOR6D"},
      {"target_TCP_pose", "VECTOR6D"}, {"actual_q", "VECTOR6D"},
      {"robot_mode", "INT32"},         {"safety_mode", "INT32"},
      {"safety_status", "INT32"},      {"safety_status_bits", "UINT32"},
      {"runtime_state", "UINT32"},     {"robot_status_bits", "UINT32"},
      {"speed_scaling", "DOUBLE"}};
  for (const auto& [n, t] : kFixed)
    if (name == n) return std::string(t);
  auto numbered = [&](const std::string& prefix, int lo, int hi) {
    if (name.rfind(prefix, 0) != 0) return false;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 3 ||
        !std::all_of(digits.begin(), digits.end(), ::isdigit))
      return false;
    const int k = std::atoi(digits.c_str());
    return k >= lo && k <= hi;
  };
  if (numbered("input_int_register_", 0, 47) || numbered("output_int_register_", 0, 47))
    return std::string("INT32");
  if (numbered("input_double_register_", 0, 47) || numbered("output_double_register_", 0, 47))
    return std::string("DOUBLE");
  if (numbered("input_bit_register_", 64, 127)) return std::string("BOOL");
  return std::nullopt;
}

}  // namespace

double ManualClock::now() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return t_;
}
void ManualClock::advance(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  t_ += seconds;
}

FakeUrController::FakeUrController(FakeUrOptions options)
    : options_(options), pose_(options.initial_pose), start_ns_(monotonicNs()) {
  rtde_listen_ = listenLoopback(rtde_port_);
  script_listen_ = listenLoopback(script_port_);
  rtde_thread_ = std::thread([this] { rtdeLoop(); });
  script_thread_ = std::thread([this] { scriptLoop(); });
}

FakeUrController::~FakeUrController() {
  quit_ = true;
  rtde_thread_.join();
  script_thread_.join();
  close(rtde_listen_);
  close(script_listen_);
}

double FakeUrController::steadyNow() const {
  return static_cast<double>(monotonicNs() - start_ns_) * 1e-9;
}
double FakeUrController::now() const {
  return options_.clock ? options_.clock->now() : steadyNow();
}

void FakeUrController::disconnect() {
  disconnect_ = true;
}
void FakeUrController::stall(bool on) {
  stall_ = on;
}
void FakeUrController::injectRaw(ur::Bytes bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  raw_.push_back(std::move(bytes));
}

void FakeUrController::protectiveStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  const double t = now();
  safety_mode_ = 3;
  safety_bits_ = 1u << 2;
  if (!stop_) stopArm("protective stop", t, t);
  runtime_state_ = 4;  // paused (also reported during a protective stop)
}

std::vector<InputUpdate> FakeUrController::updates() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return updates_;
}
std::vector<std::string> FakeUrController::scripts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return scripts_;
}
std::array<double, 6> FakeUrController::pose() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pose_;
}
std::optional<ArmStop> FakeUrController::armStop() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stop_;
}
std::optional<double> FakeUrController::watchdogSeconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return watchdog_s_;
}
double FakeUrController::stateRateHz() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rate_hz_;
}
int FakeUrController::stateSent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sent_;
}
bool FakeUrController::waitForArmStep(double timeout_s) const {
  // stepArm reads the clock and counts under mutex_: a count above this one is a later step.
  std::int64_t steps;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    steps = arm_steps_;
  }
  return waitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex_);
        return arm_steps_ > steps;
      },
      timeout_s);
}

bool FakeUrController::waitFor(const std::function<bool()>& condition, double timeout_s) const {
  const std::int64_t give_up = monotonicNs() + static_cast<std::int64_t>(timeout_s * 1e9);
  while (!condition()) {
    if (monotonicNs() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

void FakeUrController::stopArm(const std::string& reason, double time, double t) {
  stop_ = ArmStop{reason, time, last_change_, t};
  program_running_ = false;
  following_ = false;
  runtime_state_ = 1;  // stopped
}

void FakeUrController::stepArm(double t) {
  ++arm_steps_;
  if (program_running_ && following_ && !stop_ && watchdog_s_ && t - last_change_ > *watchdog_s_)
    stopArm("watchdog", last_change_ + *watchdog_s_, t);
}

void FakeUrController::rtdeLoop() {
  while (!quit_) {
    const int fd = acceptWithin(rtde_listen_, 10);
    if (fd < 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      stepArm(now());  // no client: the watchdog still runs
      continue;
    }
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    serveRtde(fd);
    close(fd);
    std::lock_guard<std::mutex> lock(mutex_);
    streaming_ = false;
  }
}

namespace {

/// Feeds `bytes` to `splitter` and hands each whole packet to `handle`; false when the bytes
/// break the framing.
template <class Handle>
bool consume(ur::PacketSplitter& splitter, ur::ByteSpan bytes, Handle handle) {
  splitter.push(bytes);
  for (;;) {
    ur::Parsed<ur::Bytes> packet = splitter.next();
    if (!packet) return splitter.needsMore();
    handle(*packet.value);
  }
}

}  // namespace

// A client that stops, pauses and closes while state packages are in flight resets the
// connection: the next send fails, but its last packets (the stop) are already here. The
// arm must see them (seen on a loaded machine: a stop the run sent never reached the fake).
void FakeUrController::drain(int fd, ur::PacketSplitter& splitter) {
  std::array<std::uint8_t, 4096> buffer{};
  for (;;) {
    const ssize_t n = recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n <= 0) return;
    const ur::ByteSpan bytes(buffer.data(), static_cast<std::size_t>(n));
    if (!consume(splitter, bytes, [&](const ur::Bytes& p) { handleRequest(fd, p); })) return;
  }
}

bool FakeUrController::serveRtde(int fd) {
  ur::PacketSplitter splitter;
  double next_send = steadyNow();
  std::array<std::uint8_t, 4096> buffer{};
  while (!quit_) {
    if (disconnect_.exchange(false)) return false;
    bool streaming;
    double period;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      streaming = streaming_;
      period = 1.0 / rate_hz_;
    }
    const double wait = streaming ? std::clamp(next_send - steadyNow(), 0.0, 0.01) : 0.01;
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(std::ceil(wait * 1000))) > 0) {
      const ssize_t n = recv(fd, buffer.data(), buffer.size(), 0);
      if (n <= 0) return false;
      const ur::ByteSpan bytes(buffer.data(), static_cast<std::size_t>(n));
      if (!consume(splitter, bytes, [&](const ur::Bytes& p) { handleRequest(fd, p); }))
        return false;  // the client broke the framing
    }
    const double t = steadyNow();
    ur::Bytes out;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stepArm(now());
      if (!streaming_ || t < next_send) continue;
      for (const ur::Bytes& raw : raw_) out.insert(out.end(), raw.begin(), raw.end());
      raw_.clear();
      if (!stall_) {
        const ur::Bytes state = statePackage();
        out.insert(out.end(), state.begin(), state.end());
        ++sent_;
      }
      next_send += period;
      if (next_send < t - period) next_send = t;
    }
    if (!out.empty() && !sendAll(fd, out)) {
      drain(fd, splitter);
      return false;
    }
  }
  return false;
}

ur::Bytes FakeUrController::statePackage() {
  std::vector<ur::FieldValue> values;
  for (const std::string& name : output_names_) {
    ur::FieldValue v;
    if (name == "timestamp") v.reals[0] = now();
    if (name == "actual_TCP_pose" || name == "target_TCP_pose") v.reals = pose_;
    if (name == "robot_mode") v.integer = 7;  // RUNNING
    if (name == "safety_mode" || name == "safety_status") v.integer = safety_mode_;
    if (name == "safety_status_bits") v.integer = safety_bits_;
    if (name == "runtime_state") v.integer = runtime_state_;
    if (name == "speed_scaling") v.reals[0] = 1.0;
    values.push_back(v);
  }
  return ur::encodeDataPackage(output_recipe_.id, output_recipe_.types, values);
}

void FakeUrController::handleRequest(int fd, const ur::Bytes& packet) {
  const std::uint8_t type = packet[2];
  const ur::ByteSpan body(packet.data() + 3, packet.size() - 3);
  auto reply = [&](const ur::Bytes& b) { sendAll(fd, ur::encodePacket(type, b)); };
  auto typeList = [](std::uint8_t id, const std::vector<std::string>& names, ur::Recipe* recipe) {
    ur::Bytes b{id};
    std::string list;
    bool all_found = true;
    recipe->id = id;
    recipe->types.clear();
    for (const std::string& n : names) {
      const std::optional<std::string> t = fieldType(n);
      list += (list.empty() ? "" : ",") + t.value_or("NOT_FOUND");
      if (t) recipe->types.push_back(*ur::fieldTypeFromName(*t));
      all_found = all_found && t.has_value();
    }
    if (!all_found) recipe->types.clear();
    b.insert(b.end(), list.begin(), list.end());
    return b;
  };
  if (type == ur::rtde::kProtocolVersion) {
    const bool v2 = body.size() == 2 && body[0] == 0 && body[1] == 2;
    reply({static_cast<std::uint8_t>(v2 && options_.accept_v2 ? 1 : 0)});
  } else if (type == ur::rtde::kControllerVersion) {
    ur::Bytes b;
    putU32(b, options_.controller_major), putU32(b, 11), putU32(b, 0), putU32(b, 0);
    reply(b);
  } else if (type == ur::rtde::kOutputSetup) {
    ur::Parsed<ur::SetupRequest> request = ur::parseOutputSetupRequest(body);
    if (!request) return reply({0});
    std::lock_guard<std::mutex> lock(mutex_);
    output_names_ = request.value->names;
    rate_hz_ =
        std::min(request.value->frequency_hz, options_.controller_major >= 5 ? 500.0 : 125.0);
    const ur::Bytes b = typeList(1, output_names_, &output_recipe_);
    reply(b);
  } else if (type == ur::rtde::kInputSetup) {
    ur::Parsed<ur::SetupRequest> request = ur::parseInputSetupRequest(body);
    if (!request) return reply({0});
    std::lock_guard<std::mutex> lock(mutex_);
    input_names_ = request.value->names;
    const ur::Bytes b = typeList(2, input_names_, &input_recipe_);
    reply(b);
  } else if (type == ur::rtde::kStart || type == ur::rtde::kPause) {
    std::lock_guard<std::mutex> lock(mutex_);
    streaming_ = type == ur::rtde::kStart && !output_recipe_.types.empty();
    reply({static_cast<std::uint8_t>(type == ur::rtde::kPause || streaming_ ? 1 : 0)});
  } else if (type == ur::rtde::kDataPackage) {
    std::lock_guard<std::mutex> lock(mutex_);
    ur::Parsed<ur::DataPackage> data = ur::parseDataPackage(body, input_recipe_);
    if (!data) return;
    const double t = now();
    InputUpdate u;
    u.time = t;
    for (std::size_t i = 0; i < input_names_.size(); ++i) {
      const ur::FieldValue& v = data.value->values[i];
      if (input_names_[i] == "input_int_register_24") u.heartbeat = v.integer;
      if (input_names_[i] == "input_int_register_25") u.mode = v.integer;
      for (int k = 0; k < 6; ++k)
        if (input_names_[i] == "input_double_register_" + std::to_string(24 + k))
          u.target[k] = v.reals[0];
    }
    updates_.push_back(u);
    if (!program_running_ || stop_) return;  // a stopped arm never moves again
    if (u.mode == 2) return stopArm("stop command", t, t);
    if (u.mode != 1) return;
    if (!following_) {
      following_ = true;
      last_heartbeat_ = u.heartbeat;
      last_change_ = t;
    } else {
      if (watchdog_s_ && t - last_change_ > *watchdog_s_)
        return stopArm("watchdog", last_change_ + *watchdog_s_, t);
      if (u.heartbeat != last_heartbeat_) last_heartbeat_ = u.heartbeat, last_change_ = t;
    }
    pose_ = u.target;
    if (++follow_updates_ == options_.protective_stop_after_updates) {
      safety_mode_ = 3;
      safety_bits_ = 1u << 2;
      stopArm("protective stop", t, t);
      runtime_state_ = 4;
    }
  }
}

void FakeUrController::scriptLoop() {
  while (!quit_) {
    const int fd = acceptWithin(script_listen_, 10);
    if (fd < 0) continue;
    std::string text;
    char buffer[4096];
    const std::int64_t give_up = monotonicNs() + 5'000'000'000;
    while (!quit_ && monotonicNs() < give_up) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 10) <= 0) continue;
      const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
      if (n <= 0) break;
      text.append(buffer, static_cast<std::size_t>(n));
    }
    close(fd);
    std::lock_guard<std::mutex> lock(mutex_);
    scripts_.push_back(text);
    if (text.find("def ") == std::string::npos || text.empty() || text.back() != '\n') continue;
    const std::string call = "rtde_set_watchdog(\"input_int_register_24\",";
    if (const std::size_t at = text.find(call); at != std::string::npos) {
      const double hz = std::strtod(text.c_str() + at + call.size(), nullptr);
      if (hz > 0) watchdog_s_ = 1.0 / hz;
    }
    if (safety_mode_ == 1) {
      program_running_ = true;
      following_ = false;
      stop_.reset();
      runtime_state_ = 2;  // playing
    }
  }
}

}  // namespace softafford::fakes
