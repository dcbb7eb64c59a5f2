// The driver's own motion limits, checked on every commanded target in the arm's base frame.
// A command outside them is refused (an actuator fault), never clipped.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>

namespace softafford::ur {

struct MotionLimits {
  double max_step = 0.0;          ///< m, largest target change in one control step
  double max_speed = 0.0;         ///< m/s, largest target change / dt
  double max_acceleration = 0.0;  ///< m/s^2, largest change of that speed vector / dt
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();  ///< workspace box, base frame, m
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
};

/// Why moving the target from `from` to `to` in one step of `dt` s, after a step whose
/// velocity was `previous_velocity` (m/s), breaks a limit; nullopt if it does not.
std::optional<std::string> checkMotion(const MotionLimits& limits, const Eigen::Vector3d& from,
                                       const Eigen::Vector3d& to,
                                       const Eigen::Vector3d& previous_velocity, double dt);

}  // namespace softafford::ur
