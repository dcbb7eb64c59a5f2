#include "follower_program.hpp"

#include <cstdio>

namespace softafford::ur {

std::string followerProgram(const FollowerProgramOptions& o) {
  const std::string hb = "input_int_register_" + std::to_string(kHeartbeatRegister);
  const std::string beat =
      "read_input_integer_register(" + std::to_string(kHeartbeatRegister) + ")";
  const std::string mode = "read_input_integer_register(" + std::to_string(kModeRegister) + ")";
  std::string pose = "p[";
  for (int i = 0; i < 6; ++i)
    pose += (i ? ", " : "") + std::string("read_input_float_register(") +
            std::to_string(kTargetRegister + i) + ")";
  pose += "]";
  char numbers[512];
  std::snprintf(numbers, sizeof(numbers),
                "  watchdog_s = %.6f\n  servo_t = %.6f\n  lookahead = %.6f\n  gain = %.1f\n"
                "  stop_a = %.6f\n",
                o.watchdog_s, o.servo_time_s, o.lookahead_s, o.gain, o.stop_deceleration);
  char watchdog[160];
  std::snprintf(watchdog, sizeof(watchdog), "  rtde_set_watchdog(\"%s\", %.6f, \"stop\")\n",
                hb.c_str(), 1.0 / o.watchdog_s);
  std::string s;
  s += "def softafford_follow():\n";
  s += numbers;
  s += "  textmsg(\"softafford: holding until the first command\")\n";
  s += "  while " + mode + " == 0:\n    sync()\n  end\n";
  s += "  if " + mode + " == 1:\n";
  s += "  " + std::string(watchdog);
  s += "    last = " + beat + "\n";
  s += "    unchanged = 0.0\n";
  s += "    following = True\n";
  s += "    while following:\n";
  s += "      beat = " + beat + "\n";
  s += "      if beat != last:\n        last = beat\n        unchanged = 0.0\n";
  s += "      else:\n        unchanged = unchanged + servo_t\n      end\n";
  s += "      if " + mode + " != 1 or unchanged > watchdog_s:\n";
  s += "        following = False\n";
  s += "      else:\n";
  s += "        target = " + pose + "\n";
  s += "        servoj(get_inverse_kin(target, qnear=get_actual_joint_positions()), 0, 0, "
       "servo_t, lookahead, gain)\n";
  s += "      end\n";
  s += "    end\n";
  s += "  end\n";
  s += "  stopl(stop_a)\n";
  s += "  textmsg(\"softafford: stopped\")\n";
  s += "end\n";
  s += "softafford_follow()\n";
  return s;
}

}  // namespace softafford::ur
