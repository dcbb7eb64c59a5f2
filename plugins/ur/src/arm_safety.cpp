#include "arm_safety.hpp"

#include <cstdio>
#include <utility>

namespace softafford::ur {

std::optional<std::string> safetyFault(int safety_mode, std::uint32_t bits) {
  // safety_status_bits: 2 protective stop, 4 safeguard stop, 5 system e-stop, 6 robot e-stop,
  // 7 e-stop, 8 violation, 9 fault, 10 stopped due to safety.
  static const std::pair<int, const char*> kBits[] = {
      {2, "protective stop"},      {4, "safeguard stop"},        {5, "system emergency stop"},
      {6, "robot emergency stop"}, {7, "emergency stop"},        {8, "safety violation"},
      {9, "safety fault"},         {10, "stopped due to safety"}};
  for (const auto& [bit, name] : kBits)
    if (bits & (1u << bit))
      return std::string(name) + " (safety_status_bits 0x" + [bits] {
        char hex[16];
        std::snprintf(hex, sizeof(hex), "%x", bits);
        return std::string(hex);
      }() + ")";
  static const char* kModes[] = {"",
                                 "NORMAL",
                                 "REDUCED",
                                 "PROTECTIVE_STOP",
                                 "RECOVERY",
                                 "SAFEGUARD_STOP",
                                 "SYSTEM_EMERGENCY_STOP",
                                 "ROBOT_EMERGENCY_STOP",
                                 "VIOLATION",
                                 "FAULT",
                                 "VALIDATE_JOINT_ID",
                                 "UNDEFINED",
                                 "AUTOMATIC_MODE_SAFEGUARD_STOP",
                                 "SYSTEM_THREE_POSITION_ENABLING_STOP"};
  if (safety_mode == 1 || safety_mode == 2) return std::nullopt;
  const std::string name = safety_mode >= 0 && safety_mode <= 13 ? kModes[safety_mode] : "";
  return "safety mode " + std::to_string(safety_mode) + (name.empty() ? "" : " (" + name + ")");
}

std::string robotModeName(int mode) {
  static const char* kNames[] = {"NO_CONTROLLER", "DISCONNECTED",     "CONFIRM_SAFETY", "BOOTING",
                                 "POWER_OFF",     "POWER_ON",         "IDLE",           "BACKDRIVE",
                                 "RUNNING",       "UPDATING_FIRMWARE"};
  const std::string name = mode >= -1 && mode <= 8 ? kNames[mode + 1] : "unknown";
  return "robot mode " + std::to_string(mode) + " (" + name + ")";
}

}  // namespace softafford::ur
