// The URScript program that moves the arm: it follows targets written to RTDE input
// registers and stops the arm by itself when they stop coming.
//
// Registers (24-47 are for external RTDE clients; 0-23 may belong to a fieldbus):
//   input_int_register_24     heartbeat: the driver increments it with every command
//   input_int_register_25     mode: 0 hold (before the first command), 1 follow, 2 stop
//   input_double_register_24..29  target TCP pose in the base frame (m, rotation vector rad)
// The program waits (still) in mode 0; in mode 1 it arms rtde_set_watchdog on the heartbeat
// ("stop" when no update arrives within watchdog_s), servos to the target each cycle with
// servoj(get_inverse_kin(target)) and also counts the time the heartbeat has not changed; if
// that exceeds watchdog_s, or the mode leaves 1, it calls stopl and ends.
#pragma once

#include <string>

namespace softafford::ur {

inline constexpr int kHeartbeatRegister = 24;  // input_int_register_24
inline constexpr int kModeRegister = 25;       // input_int_register_25
inline constexpr int kTargetRegister = 24;     // input_double_register_24..29
enum class FollowMode { Hold = 0, Follow = 1, Stop = 2 };

struct FollowerProgramOptions {
  double watchdog_s = 0.1;         ///< stop when the heartbeat has not changed for this long
  double servo_time_s = 0.008;     ///< servoj t: one controller cycle (0.002 on e-Series)
  double lookahead_s = 0.1;        ///< servoj lookahead_time (0.03 - 0.2)
  double gain = 300;               ///< servoj gain (100 - 2000)
  double stop_deceleration = 1.0;  ///< stopl deceleration, m/s^2
};

/// The program text (newline-terminated), named softafford_follow.
std::string followerProgram(const FollowerProgramOptions& options);

}  // namespace softafford::ur
