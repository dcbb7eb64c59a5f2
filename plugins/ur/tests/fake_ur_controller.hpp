// A fake Universal Robots controller on 127.0.0.1 for the `ur` driver's tests: an RTDE server
// (protocol v2 framing, recipes with the real field types, NOT_FOUND for unknown names,
// state packages at the client's rate) and a URScript port that records every program.
//
// The arm model: once a program arrives the runtime state is "playing"; in follow mode
// (input_int_register_25 = 1) the TCP pose jumps to the commanded target of each update
// (input_double_register_24..29). The program's watchdog is modelled by the fake's own rule,
// on the fake's arm clock: in follow mode, no new heartbeat (input_int_register_24) within W
// seconds stops the arm, W = 1 / the frequency the uploaded program gives rtde_set_watchdog;
// the stop is recorded at last_update + W (when the program would have stopped it). Mode 2
// (stop) stops it at once. A stopped arm never moves again.
//
// The arm clock (update, stop and state times, the watchdog's rule) is the steady clock by
// default, or a ManualClock the test advances (FakeUrOptions::clock): then W passes only when
// the test lets it, never because a loaded machine stalled a thread for longer than W (issue
// 22). The state stream is paced on the steady clock either way.
//
// Fault injection: disconnect, stall (no more state), raw bytes (malformed, short, oversized
// packets), a protective stop (now or after N follow updates).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "rtde_protocol.hpp"

namespace softafford::fakes {

/// A clock that moves only when told to (thread-safe): the test's time for the fake arm.
class ManualClock {
 public:
  double now() const;
  void advance(double seconds);

 private:
  mutable std::mutex mutex_;
  double t_ = 0.0;
};

struct FakeUrOptions {
  std::array<double, 6> initial_pose{};    ///< TCP pose at start (base frame)
  int protective_stop_after_updates = -1;  ///< protective stop after this many follow updates
  std::uint32_t controller_major = 5;      ///< 5: e-Series (500 Hz cap), 3: CB3 (125 Hz)
  bool accept_v2 = true;                   ///< answer the v2 request with "accepted"
  /// The arm clock (above); nullptr: seconds since construction, steady clock. Outlives the
  /// fake.
  const ManualClock* clock = nullptr;
};

/// One input data package as received.
struct InputUpdate {
  double time = 0.0;  ///< fake clock, s
  std::int64_t heartbeat = 0, mode = 0;
  std::array<double, 6> target{};
};

/// Why and when the arm stopped.
struct ArmStop {
  std::string reason;             ///< "watchdog", "stop command", "protective stop"
  double time = 0.0;              ///< fake clock, s (watchdog: last_update + W)
  double last_update_time = 0.0;  ///< of the last heartbeat change before the stop
  double detected_time = 0.0;     ///< fake clock when the fake noticed
};

class FakeUrController {
 public:
  explicit FakeUrController(FakeUrOptions options = {});
  ~FakeUrController();
  FakeUrController(const FakeUrController&) = delete;
  FakeUrController& operator=(const FakeUrController&) = delete;

  int rtdePort() const { return rtde_port_; }
  int scriptPort() const { return script_port_; }
  /// The arm clock (s): FakeUrOptions::clock, or seconds since construction (steady clock).
  double now() const;

  // Fault injection.
  void disconnect();                ///< closes the RTDE connection now
  void stall(bool on);              ///< stops (true) or resumes sending state packages
  void injectRaw(ur::Bytes bytes);  ///< raw bytes sent on the RTDE stream before the next state
  void protectiveStop();

  // Records.
  std::vector<InputUpdate> updates() const;
  std::vector<std::string> scripts() const;
  std::array<double, 6> pose() const;
  std::optional<ArmStop> armStop() const;
  /// W of the uploaded program's rtde_set_watchdog (s); nullopt before a program with one.
  std::optional<double> watchdogSeconds() const;
  double stateRateHz() const;  ///< the rate the client asked for (capped)
  int stateSent() const;       ///< state packages sent so far
  /// Waits (at most `timeout_s`) until the arm model is stepped again: that step reads the arm
  /// clock after this call began, so the watchdog's rule has seen the clock's time at the call.
  bool waitForArmStep(double timeout_s) const;
  /// Polls `condition` every millisecond until it holds or `timeout_s` passes.
  bool waitFor(const std::function<bool()>& condition, double timeout_s) const;

 private:
  void rtdeLoop();
  void scriptLoop();
  bool serveRtde(int fd);  // false: client gone
  void handleRequest(int fd, const ur::Bytes& packet);
  void stepArm(double t);  // under mutex_
  void stopArm(const std::string& reason, double time, double t);
  void drain(int fd, ur::PacketSplitter& splitter);  // handles what the client sent last
  double steadyNow() const;                          // s since construction (pacing)
  ur::Bytes statePackage();

  FakeUrOptions options_;
  int rtde_listen_ = -1, script_listen_ = -1, rtde_port_ = 0, script_port_ = 0;
  std::atomic<bool> quit_{false}, stall_{false}, disconnect_{false};
  std::thread rtde_thread_, script_thread_;

  mutable std::mutex mutex_;
  std::vector<std::string> output_names_;
  ur::Recipe output_recipe_, input_recipe_;
  std::vector<std::string> input_names_;
  double rate_hz_ = 125.0;
  bool streaming_ = false;
  std::vector<ur::Bytes> raw_;
  std::vector<InputUpdate> updates_;
  std::vector<std::string> scripts_;
  std::array<double, 6> pose_{};
  std::optional<double> watchdog_s_;
  bool program_running_ = false, following_ = false;
  std::int64_t last_heartbeat_ = 0;
  double last_change_ = 0.0;
  int follow_updates_ = 0;
  int safety_mode_ = 1;
  std::uint32_t safety_bits_ = 1, runtime_state_ = 1;
  std::optional<ArmStop> stop_;
  int sent_ = 0;
  std::int64_t arm_steps_ = 0;
  std::int64_t start_ns_ = 0;
};

}  // namespace softafford::fakes
