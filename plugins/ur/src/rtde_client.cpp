#include "rtde_client.hpp"

#include <asio.hpp>

#include "softafford/config_error.hpp"

namespace softafford::ur {
namespace {

const std::vector<std::string> kOutputs = {"timestamp",   "actual_TCP_pose",    "robot_mode",
                                           "safety_mode", "safety_status_bits", "runtime_state"};

using Seconds = std::chrono::duration<double>;

asio::ip::tcp::endpoint endpointOf(const std::string& host, int port) {
  asio::error_code ec;
  const asio::ip::address address = asio::ip::make_address(host, ec);
  if (ec) throw RuntimeFault("ur: host '" + host + "' is not a numeric IP address");
  return {address, static_cast<unsigned short>(port)};
}

/// Runs one asynchronous operation on `io` to completion or until `timeout_s`; throws
/// RuntimeFault("<what>: ...") on a timeout or an error.
template <class Start>
void runWithTimeout(asio::io_context& io, asio::ip::tcp::socket& socket, double timeout_s,
                    const std::string& what, Start start) {
  std::optional<asio::error_code> result;
  io.restart();
  start([&result](const asio::error_code& ec, auto&&...) { result = ec; });
  io.run_for(std::chrono::duration_cast<std::chrono::nanoseconds>(Seconds(timeout_s)));
  if (!result) {
    asio::error_code ignored;
    socket.close(ignored);
    io.restart();
    io.run_for(std::chrono::milliseconds(100));  // let the cancelled handler run
    throw RuntimeFault(what + ": no answer within " + std::to_string(timeout_s) + " s");
  }
  if (*result) throw RuntimeFault(what + ": " + result->message());
}

}  // namespace

struct RtdeClient::Impl {
  asio::io_context io;
  asio::ip::tcp::socket socket{io};
  asio::steady_timer stale_timer{io};
  std::array<std::uint8_t, 4096> read_buffer{};
  PacketSplitter splitter;
  std::deque<Bytes> writes;
  bool writing = false;

  /// Reads one whole packet during the handshake (bounded by `timeout_s`).
  Bytes readPacket(double timeout_s, const std::string& what) {
    std::array<std::uint8_t, 3> header{};
    runWithTimeout(io, socket, timeout_s, what,
                   [&](auto handler) { asio::async_read(socket, asio::buffer(header), handler); });
    Parsed<PacketHeader> h = parsePacketHeader(header);
    if (!h) throw RuntimeFault(what + ": " + h.error);
    Bytes packet(header.begin(), header.end());
    packet.resize(h.value->size);
    if (h.value->size > 3) {
      runWithTimeout(io, socket, timeout_s, what, [&](auto handler) {
        asio::async_read(socket, asio::buffer(packet.data() + 3, packet.size() - 3), handler);
      });
    }
    return packet;
  }
  void write(const Bytes& bytes, double timeout_s, const std::string& what) {
    runWithTimeout(io, socket, timeout_s, what,
                   [&](auto handler) { asio::async_write(socket, asio::buffer(bytes), handler); });
  }
};

RtdeClient::RtdeClient(Logger& logger, std::string source)
    : logger_(logger), source_(std::move(source)), impl_(std::make_unique<Impl>()) {}

RtdeClient::~RtdeClient() {
  close();
}

void RtdeClient::open(const RtdeSettings& settings, const std::vector<std::string>& inputs) {
  settings_ = settings;
  Impl& m = *impl_;
  const double timeout = settings.connect_timeout_s;
  const std::string where = "RTDE " + settings.host + ":" + std::to_string(settings.port) + ": ";
  const asio::ip::tcp::endpoint endpoint = endpointOf(settings.host, settings.port);
  runWithTimeout(m.io, m.socket, timeout, where + "connect",
                 [&](auto handler) { m.socket.async_connect(endpoint, handler); });
  m.socket.set_option(asio::ip::tcp::no_delay(true));

  // Reads replies, logging (and skipping) text messages, until one of type `type`.
  auto request = [&](const Bytes& packet, std::uint8_t type, const std::string& what) {
    m.write(packet, timeout, where + what);
    for (int skipped = 0; skipped < 64; ++skipped) {
      Bytes reply = m.readPacket(timeout, where + what);
      const ByteSpan body(reply.data() + 3, reply.size() - 3);
      if (reply[2] == type) return Bytes(body.begin(), body.end());
      if (reply[2] == rtde::kTextMessage) {
        if (Parsed<TextMessage> text = parseTextMessage(body))
          logger_.log(text.value->level <= 1 ? LogLevel::Error : LogLevel::Info, source_,
                      "controller: " + text.value->source + ": " + text.value->message);
      }
    }
    throw RuntimeFault(where + what + ": no reply among 64 packets");
  };

  Bytes body = request(encodeProtocolVersionRequest(2), rtde::kProtocolVersion, "protocol version");
  Parsed<bool> accepted = parseProtocolVersionReply(body);
  if (!accepted) throw RuntimeFault(where + accepted.error);
  if (!*accepted.value)
    throw RuntimeFault(where +
                       "the controller refuses RTDE protocol version 2 (this driver "
                       "needs v2: PolyScope 3.4 / 5.0 or later)");
  body = request(encodePacket(rtde::kControllerVersion, {}), rtde::kControllerVersion,
                 "controller version");
  Parsed<ControllerVersion> version = parseControllerVersion(body);
  if (!version) throw RuntimeFault(where + version.error);
  version_ = *version.value;
  const double max_hz = version_.major >= 5 ? 500.0 : 125.0;
  double hz = settings.frequency_hz;
  if (hz > max_hz) {
    logger_.warn(source_, "frequency " + std::to_string(hz) + " Hz is above this controller's " +
                              std::to_string(max_hz) + " Hz: using " + std::to_string(max_hz));
    hz = max_hz;
  }
  body = request(encodeOutputSetup(hz, kOutputs), rtde::kOutputSetup, "output setup");
  Parsed<Recipe> output = parseRecipeReply(body, kOutputs);
  if (!output) throw RuntimeFault(where + output.error);
  const std::vector<FieldType> expected = {FieldType::Double, FieldType::Vector6d,
                                           FieldType::Int32,  FieldType::Int32,
                                           FieldType::Uint32, FieldType::Uint32};
  if (output.value->types != expected)
    throw RuntimeFault(where + "output recipe has unexpected field types");
  output_ = *output.value;
  body = request(encodeInputSetup(inputs), rtde::kInputSetup, "input setup");
  Parsed<Recipe> input = parseRecipeReply(body, inputs);
  if (!input) throw RuntimeFault(where + input.error);
  input_ = *input.value;
  body = request(encodePacket(rtde::kStart, {}), rtde::kStart, "start");
  accepted = parseAcceptedReply(body);
  if (!accepted || !*accepted.value) throw RuntimeFault(where + "the controller refused to start");

  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_valid_ = std::chrono::steady_clock::now();
  }
  open_ = true;
  m.io.restart();
  reader_ = std::thread([this] { readLoop(); });
}

void RtdeClient::readLoop() {
  Impl& m = *impl_;
  std::function<void()> read = [&] {
    m.socket.async_read_some(
        asio::buffer(m.read_buffer), [&](const asio::error_code& ec, std::size_t n) {
          if (ec) {
            if (ec != asio::error::operation_aborted)
              setFault("RTDE connection lost: " + ec.message());
            return;
          }
          m.splitter.push(ByteSpan(m.read_buffer.data(), n));
          for (;;) {
            Parsed<Bytes> packet = m.splitter.next();
            if (!packet) {
              if (m.splitter.needsMore()) break;
              logger_.log(LogLevel::Error, source_, "rejected RTDE stream: " + packet.error);
              setFault("malformed RTDE stream: " + packet.error);
              return;
            }
            handlePacket(*packet.value);
          }
          read();
        });
  };
  std::function<void()> watch = [&] {
    m.stale_timer.expires_after(std::chrono::duration_cast<std::chrono::nanoseconds>(
        Seconds(settings_.stale_timeout_s / 4)));
    m.stale_timer.async_wait([&](const asio::error_code& ec) {
      if (ec) return;
      double age;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        age = Seconds(std::chrono::steady_clock::now() - last_valid_).count();
      }
      if (age > settings_.stale_timeout_s) {
        char text[160];
        std::snprintf(text, sizeof(text),
                      "RTDE stream stalled: no valid state for %.3f s (limit %.3f s)", age,
                      settings_.stale_timeout_s);
        setFault(text);
        return;
      }
      watch();
    });
  };
  read();
  watch();
  try {
    m.io.run();
  } catch (const std::exception& e) {
    setFault(std::string("RTDE reader: ") + e.what());
  }
}

void RtdeClient::handlePacket(const Bytes& packet) {
  const ByteSpan body(packet.data() + 3, packet.size() - 3);
  if (packet[2] == rtde::kDataPackage) {
    Parsed<DataPackage> data = parseDataPackage(body, output_);
    if (!data) {
      ++rejected_;
      logger_.log(LogLevel::Error, source_, "rejected RTDE packet: " + data.error);
      return;
    }
    const auto& v = data.value->values;
    std::lock_guard<std::mutex> lock(mutex_);
    state_.timestamp = v[0].reals[0];
    state_.tcp_pose = v[1].reals;
    state_.robot_mode = static_cast<int>(v[2].integer);
    state_.safety_mode = static_cast<int>(v[3].integer);
    state_.safety_status_bits = static_cast<std::uint32_t>(v[4].integer);
    state_.runtime_state = static_cast<std::uint32_t>(v[5].integer);
    ++state_.sequence;
    last_valid_ = std::chrono::steady_clock::now();
    changed_.notify_all();
  } else if (packet[2] == rtde::kTextMessage) {
    Parsed<TextMessage> text = parseTextMessage(body);
    if (!text) {
      ++rejected_;
      logger_.log(LogLevel::Error, source_, "rejected RTDE packet: " + text.error);
      return;
    }
    logger_.log(text.value->level <= 1 ? LogLevel::Error : LogLevel::Info, source_,
                "controller: " + text.value->source + ": " + text.value->message);
  }
}

void RtdeClient::setFault(const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (fault_) return;
    fault_ = why;
    changed_.notify_all();
  }
  logger_.log(LogLevel::Error, source_, why);
  asio::error_code ignored;
  impl_->stale_timer.cancel();
  impl_->socket.close(ignored);
}

std::optional<ArmState> RtdeClient::waitFor(const std::function<bool(const ArmState&)>& accept,
                                            double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool met = changed_.wait_for(lock, Seconds(timeout_s), [&] {
    return fault_.has_value() || (state_.sequence > 0 && accept(state_));
  });
  if (!met || fault_) return std::nullopt;
  return state_;
}

ArmState RtdeClient::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

std::optional<std::string> RtdeClient::fault() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return fault_;
}

bool RtdeClient::send(const std::vector<FieldValue>& values) noexcept {
  if (!open_) return false;
  try {
    Bytes packet = encodeDataPackage(input_.id, input_.types, values);
    Impl& m = *impl_;
    asio::post(m.io, [this, packet = std::move(packet)]() mutable {
      impl_->writes.push_back(std::move(packet));
      if (!impl_->writing) writeNext();
    });
    return !fault();
  } catch (...) {
    return false;
  }
}

void RtdeClient::writeNext() {
  Impl& m = *impl_;
  if (m.writes.empty()) {
    m.writing = false;
    return;
  }
  m.writing = true;
  asio::async_write(m.socket, asio::buffer(m.writes.front()),
                    [this](const asio::error_code& ec, std::size_t) {
                      Impl& m = *impl_;
                      m.writes.pop_front();
                      if (ec) {
                        m.writing = false;
                        m.writes.clear();
                        if (ec != asio::error::operation_aborted)
                          setFault("RTDE connection lost while sending: " + ec.message());
                        return;
                      }
                      writeNext();
                    });
}

void RtdeClient::close() noexcept {
  if (!open_.exchange(false)) return;
  try {
    Impl& m = *impl_;
    // Pause, then close, on the I/O thread after the queued writes.
    asio::post(m.io, [this] {
      Impl& m = *impl_;
      asio::error_code ignored;
      const Bytes pause = encodePacket(rtde::kPause, {});
      if (m.socket.is_open()) asio::write(m.socket, asio::buffer(pause), ignored);
      m.stale_timer.cancel();
      m.socket.close(ignored);
      m.io.stop();
    });
    if (reader_.joinable()) reader_.join();
  } catch (...) {
  }
}

void sendScript(const std::string& host, int port, const std::string& text, double timeout_s) {
  asio::io_context io;
  asio::ip::tcp::socket socket(io);
  const std::string where = "URScript " + host + ":" + std::to_string(port) + ": ";
  const asio::ip::tcp::endpoint endpoint = endpointOf(host, port);
  runWithTimeout(io, socket, timeout_s, where + "connect",
                 [&](auto handler) { socket.async_connect(endpoint, handler); });
  runWithTimeout(io, socket, timeout_s, where + "send",
                 [&](auto handler) { asio::async_write(socket, asio::buffer(text), handler); });
  asio::error_code ignored;
  socket.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  socket.close(ignored);
}

}  // namespace softafford::ur
