#include "motion_limits.hpp"

#include <cstdio>

namespace softafford::ur {
namespace {
std::string format(const char* fmt, double a, double b) {
  char text[200];
  std::snprintf(text, sizeof(text), fmt, a, b);
  return text;
}
}  // namespace

std::optional<std::string> checkMotion(const MotionLimits& limits, const Eigen::Vector3d& from,
                                       const Eigen::Vector3d& to,
                                       const Eigen::Vector3d& previous_velocity, double dt) {
  if (!to.allFinite()) return std::string("non-finite target");
  const Eigen::Vector3d step = to - from;
  if (step.norm() > limits.max_step)
    return format("step of %.6g m exceeds max_step %.6g m", step.norm(), limits.max_step);
  const Eigen::Vector3d velocity = step / dt;
  if (velocity.norm() > limits.max_speed)
    return format("speed %.6g m/s exceeds max_speed %.6g m/s", velocity.norm(), limits.max_speed);
  const double acceleration = (velocity - previous_velocity).norm() / dt;
  if (acceleration > limits.max_acceleration)
    return format("acceleration %.6g m/s^2 exceeds max_acceleration %.6g m/s^2", acceleration,
                  limits.max_acceleration);
  for (int i = 0; i < 3; ++i) {
    if (to[i] < limits.box_min[i] || to[i] > limits.box_max[i]) {
      const char* axis[] = {"x", "y", "z"};
      char text[200];
      std::snprintf(text, sizeof(text),
                    "target %s = %.6g m is outside the workspace box [%.6g, %.6g] m (base frame)",
                    axis[i], to[i], limits.box_min[i], limits.box_max[i]);
      return std::string(text);
    }
  }
  return std::nullopt;
}

}  // namespace softafford::ur
