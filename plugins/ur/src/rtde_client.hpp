// RTDE client (Asio): protocol v2 handshake, one output and one input recipe, and a reader
// thread that keeps the newest arm state and notices a lost, stalled or broken stream.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "rtde_protocol.hpp"
#include "softafford/log.hpp"

namespace softafford::ur {

/// The fields the output recipe asks for (protocols.md 2.4).
struct ArmState {
  double timestamp = 0.0;            ///< controller time, s
  std::array<double, 6> tcp_pose{};  ///< actual_TCP_pose: base frame, m and rotation vector
  int robot_mode = -1;
  int safety_mode = 0;
  std::uint32_t safety_status_bits = 0;
  std::uint32_t runtime_state = 0;
  std::uint64_t sequence = 0;  ///< number of valid data packages received so far
};

struct RtdeSettings {
  std::string host;  ///< numeric IPv4/IPv6 address
  int port = 30004;
  double frequency_hz = 125.0;
  double connect_timeout_s = 2.0;
  double stale_timeout_s = 0.2;  ///< no valid data package for this long: a fault
};

class RtdeClient {
 public:
  RtdeClient(Logger& logger, std::string source);
  ~RtdeClient();
  RtdeClient(const RtdeClient&) = delete;
  RtdeClient& operator=(const RtdeClient&) = delete;

  /// Connects, negotiates v2, sets up the recipes, starts the stream and the reader thread.
  /// `inputs` are the input recipe's names. Throws RuntimeFault (with the reason) on failure.
  void open(const RtdeSettings& settings, const std::vector<std::string>& inputs);
  /// Waits (at most `timeout_s`) for a state that satisfies `accept`; returns the newest state
  /// if one does, nullopt otherwise (also when the stream has failed).
  std::optional<ArmState> waitFor(const std::function<bool(const ArmState&)>& accept,
                                  double timeout_s);
  /// The newest state (sequence 0 if none yet).
  ArmState latest() const;
  /// Why the stream is no longer usable (lost, stalled, malformed), if it is not.
  std::optional<std::string> fault() const;
  /// Queues an input data package (values in input recipe order). Thread-safe, never blocks
  /// on the network, noexcept: false if the connection is gone.
  bool send(const std::vector<FieldValue>& values) noexcept;
  /// The controller's version (after open()).
  ControllerVersion controllerVersion() const { return version_; }
  /// Count of packets rejected by the decoders (logged each).
  std::uint64_t rejectedPackets() const { return rejected_.load(); }
  /// Sends pause, stops the reader thread and closes the socket. Idempotent.
  void close() noexcept;

 private:
  struct Impl;
  void readLoop();
  void writeNext();  // on the I/O thread: sends the queued packets in order
  void setFault(const std::string& why);
  void handlePacket(const Bytes& packet);

  Logger& logger_;
  std::string source_;
  std::unique_ptr<Impl> impl_;
  RtdeSettings settings_;
  ControllerVersion version_;
  Recipe output_, input_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  ArmState state_;
  std::optional<std::string> fault_;
  std::chrono::steady_clock::time_point last_valid_;
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<bool> open_{false};
  std::thread reader_;
};

/// Connects to `host:port`, writes `text`, and closes, all within `timeout_s`. Throws
/// RuntimeFault. (The URScript port: a new program replaces the running one.)
void sendScript(const std::string& host, int port, const std::string& text, double timeout_s);

}  // namespace softafford::ur
