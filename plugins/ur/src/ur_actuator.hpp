// `ur`: one Universal Robots arm driving one contact of the pipeline.
//
// State over RTDE (rtde_client.hpp); motion by the URScript follower (follower_program.hpp)
// that servos to targets written to RTDE input registers and stops the arm by itself when
// they stop. Each command is a tissue-frame displacement, turned into a base-frame target
// (arm_frame.hpp) and checked against the driver's limits (motion_limits.hpp): a command
// outside them is refused as a fault. The tool orientation is held at its value at start().
#pragma once

#include <Eigen/Dense>
#include <atomic>
#include <memory>
#include <mutex>

#include "arm_frame.hpp"
#include "follower_program.hpp"
#include "motion_limits.hpp"
#include "rtde_client.hpp"
#include "softafford/actuator.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"

namespace softafford::ur {

class UrActuator final : public Actuator {
 public:
  UrActuator(const Value& params, const PluginContext& context);
  ~UrActuator() override;
  void configureContacts(int dimension, const Vector& rest_positions) override;
  void start() override;
  ActuatorStatus command(const Vector& displacement) override;
  Vector toolPositions() const override;
  ActuatorStatus status() const override;
  void stop() noexcept override;

  /// The last commanded target TCP position, base frame (m).
  Eigen::Vector3d target() const;
  const ArmFrame& frame() const { return frame_; }
  /// Packets the RTDE decoders rejected so far (each logged).
  std::uint64_t rejectedPackets() const { return client_ ? client_->rejectedPackets() : 0; }

 private:
  ActuatorStatus health() const;
  bool sendLocked(FollowMode mode) noexcept;

  Value params_;
  PluginContext context_;
  std::string label_;  ///< "ur 127.0.0.1:30004", the source of log lines and faults
  RtdeSettings rtde_;
  int script_port_ = 30002;
  double rest_tolerance_ = 0.0;
  FollowerProgramOptions program_;
  MotionLimits limits_;
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d translation_, plane_origin_, plane_x_, plane_y_;
  ArmFrame frame_;
  Vector rest_;
  std::unique_ptr<RtdeClient> client_;

  mutable std::mutex mutex_;  // guards the command state below (stop() may come any time)
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero(), velocity_ = Eigen::Vector3d::Zero();
  std::array<double, 3> orientation_{};
  std::int64_t heartbeat_ = 0;
  std::atomic<bool> started_{false}, stopped_{false};
  std::string refusal_;
};

}  // namespace softafford::ur
