// What the arm's RTDE state says about whether it may move (protocols.md section 2.5).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace softafford::ur {

inline constexpr int kRobotModeRunning = 7;
inline constexpr int kRuntimePlaying = 2;

/// The reason the arm cannot move, from safety_mode and safety_status_bits: a protective,
/// safeguard or emergency stop, a violation or a fault. nullopt when normal or reduced.
std::optional<std::string> safetyFault(int safety_mode, std::uint32_t safety_status_bits);
/// "robot mode 3 (POWER_OFF)" style name.
std::string robotModeName(int robot_mode);

}  // namespace softafford::ur
