// A fake Qualisys QTM RT server for tests: listens on 127.0.0.1 (an ephemeral port), speaks
// the little-endian protocol of ../shared/reference/protocols.md section 1 (welcome, Version,
// GetState, GetParameters 3D, StreamFrames, StreamFrames Stop) and streams Data packets with
// a 3DNoLabels component followed by a 3D component of every label.
// Its encoder is written independently of the client's parser.
//
// Positions can be replaced while streaming (setPositions). Fault injection (thread-safe,
// takes effect at the next frame): occluded labels (NaN),
// stall (no frames, connection kept), disconnect after N frames, raw packets sent in place
// of frames (malformed, short, oversized), an Event before every reply, headers split in two
// writes.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace softafford::fakes {

struct FakeQtmOptions {
  std::vector<std::string> labels;                 ///< QTM's label order
  std::vector<std::array<float, 3>> positions_mm;  ///< per label, QTM's global frame
  bool event_before_replies = true;  ///< an Event (CaptureStarted) precedes every reply
  bool split_headers = true;         ///< every packet goes out in two writes
  int max_version_minor = 28;        ///< `Version 1.x` with x above this gets an Error
  /// The 3DNoLabels component: false, two fixed markers (clients of 3D must skip it); true,
  /// the markers of positions_mm that are not occluded, in an order rotated by one every
  /// frame (ids follow the labels), followed by `stray_mm` (reflections, other objects).
  bool unlabelled_positions = false;
  std::vector<std::array<float, 3>> stray_mm;
};

/// Little-endian encoders (public so that tests can build malformed packets).
void putU16(std::vector<std::uint8_t>& out, std::uint16_t v);
void putU32(std::vector<std::uint8_t>& out, std::uint32_t v);
void putI64(std::vector<std::uint8_t>& out, std::int64_t v);
void putF32(std::vector<std::uint8_t>& out, float v);
/// A packet of `type` with `body` behind a correct header.
std::vector<std::uint8_t> qtmPacket(std::uint32_t type, const std::vector<std::uint8_t>& body);
/// A Data packet with one 3D component (type 1) of `markers` (mm).
std::vector<std::uint8_t> qtmData3D(std::uint32_t frame, std::int64_t timestamp_us,
                                    const std::vector<std::array<float, 3>>& markers);

class FakeQtm {
 public:
  explicit FakeQtm(FakeQtmOptions options);
  ~FakeQtm();
  FakeQtm(const FakeQtm&) = delete;
  FakeQtm& operator=(const FakeQtm&) = delete;

  int port() const { return port_; }

  void setOccluded(int label, bool occluded);
  /// Replaces the positions streamed from the next frame on (one per label, mm, QTM's global
  /// frame): a simulated tissue behind the fake (tests/fakes/bench_tissue.hpp) moves them.
  void setPositions(std::vector<std::array<float, 3>> positions_mm);
  void setStalled(bool stalled);
  void stallAfter(std::uint64_t frames);       ///< stall once this many frames were sent in all
  void disconnectAfter(std::uint64_t frames);  ///< drop the connection after N more frames
  void inject(std::vector<std::uint8_t> raw);  ///< sent as is in place of the next frame

  int connections() const { return connections_; }
  std::uint64_t framesSent() const { return frames_sent_; }
  std::size_t injectedPending() const;
  std::vector<std::string> commands() const;  ///< every command received, in order

  /// Polls `condition` every 2 ms until true or `timeout_s` passed (a failure guard for
  /// tests, not a timing assert). Returns the condition's last value.
  static bool waitFor(const std::function<bool()>& condition, double timeout_s = 10.0);

 private:
  void run();
  void serve(int fd);
  bool receive(int fd, bool& streaming, double& rate);  // one packet; false: connection over
  void drain(int fd, bool& streaming, double& rate);    // the packets already here
  bool sendPacket(int fd, const std::vector<std::uint8_t>& packet);
  bool handle(int fd, const std::string& command, bool& streaming, double& rate);
  std::vector<std::uint8_t> frame();

  FakeQtmOptions options_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<int> connections_{0};
  std::atomic<std::uint64_t> frames_sent_{0};
  mutable std::mutex mutex_;  // guards the fault settings and the command log
  std::vector<bool> occluded_;
  std::vector<std::array<float, 3>> positions_mm_;
  bool stalled_ = false;
  std::uint64_t stall_after_ = UINT64_MAX;
  std::uint64_t disconnect_at_ = UINT64_MAX;
  std::deque<std::vector<std::uint8_t>> injected_;
  std::vector<std::string> commands_;
  std::thread thread_;
};

}  // namespace softafford::fakes
