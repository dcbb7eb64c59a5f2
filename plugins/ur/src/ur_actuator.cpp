#include "ur_actuator.hpp"

#include <cmath>
#include <cstdio>

#include "arm_safety.hpp"
#include "softafford/config_error.hpp"

namespace softafford::ur {
namespace {

Eigen::Vector3d vec3(const Vector& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::vector<std::string> inputNames() {
  std::vector<std::string> names = {"input_int_register_" + std::to_string(kHeartbeatRegister),
                                    "input_int_register_" + std::to_string(kModeRegister)};
  for (int i = 0; i < 6; ++i)
    names.push_back("input_double_register_" + std::to_string(kTargetRegister + i));
  return names;
}

std::string metres(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g m", x);
  return text;
}

}  // namespace

UrActuator::UrActuator(const Value& params, const PluginContext& context)
    : params_(params), context_(context) {
  rtde_.host = params.getString("host");
  rtde_.port = static_cast<int>(params.getInt("rtde_port"));
  rtde_.frequency_hz = params.getReal("frequency");
  rtde_.connect_timeout_s = params.getReal("connect_timeout");
  rtde_.stale_timeout_s = params.getReal("stale_timeout");
  script_port_ = static_cast<int>(params.getInt("script_port"));
  rest_tolerance_ = params.getReal("rest_tolerance");
  label_ = "ur " + rtde_.host + ":" + std::to_string(rtde_.port);

  const Value& servo = params.at("servo");
  program_.watchdog_s = params.getReal("watchdog");
  program_.servo_time_s = servo.getReal("time");
  program_.lookahead_s = servo.getReal("lookahead");
  program_.gain = servo.getReal("gain");
  program_.stop_deceleration = servo.getReal("stop_deceleration");

  const Value& transform = params.at("tissue_to_base");
  const Vector r = transform.getVector("rotation");
  rotation_ = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
  const double orthogonality =
      (rotation_ * rotation_.transpose() - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality > 1e-6 || rotation_.determinant() < 0)
    throw transform.errorAt("rotation",
                            "expected a proper rotation (R R^T = I, det R = +1); |R R^T - I| = " +
                                Value::formatReal(orthogonality) +
                                ", det R = " + Value::formatReal(rotation_.determinant()),
                            "ur");
  translation_ = vec3(transform.getVector("translation"));

  const Value& plane = params.at("plane");
  plane_origin_ = vec3(plane.getVector("origin"));
  plane_x_ = vec3(plane.getVector("x_axis"));
  plane_y_ = vec3(plane.getVector("y_axis"));
  if (std::abs(plane_x_.norm() - 1) > 1e-6)
    throw plane.errorAt("x_axis", "expected a unit vector", "ur");
  if (std::abs(plane_y_.norm() - 1) > 1e-6 || std::abs(plane_x_.dot(plane_y_)) > 1e-6)
    throw plane.errorAt("y_axis", "expected a unit vector orthogonal to x_axis", "ur");

  const Value& limits = params.at("limits");
  limits_.max_step = limits.getReal("max_step");
  limits_.max_speed = limits.getReal("max_speed");
  limits_.max_acceleration = limits.getReal("max_acceleration");
  limits_.box_min = vec3(limits.getVector("workspace_min"));
  limits_.box_max = vec3(limits.getVector("workspace_max"));
  for (int i = 0; i < 3; ++i)
    if (limits_.box_min[i] >= limits_.box_max[i])
      throw limits.errorAt("workspace_max", "expected workspace_min < workspace_max on every axis",
                           "ur");
  if (program_.watchdog_s <= program_.servo_time_s)
    throw params.errorAt("watchdog", "must be longer than servo.time", "ur");
}

UrActuator::~UrActuator() {
  stop();
  if (client_) client_->close();
}

void UrActuator::configureContacts(int dimension, const Vector& rest) {
  if (rest.size() != dimension)
    throw params_.error("one ur actuator drives exactly one contact (one arm), got " +
                            std::to_string(rest.size() / dimension) +
                            ": give each arm its own actuator and its contact in "
                            "`actuator_contacts: [[0], [1], ...]`",
                        "ur");
  frame_ = ArmFrame(rotation_, translation_, dimension, plane_origin_, plane_x_, plane_y_);
  rest_ = rest;
  const Eigen::Vector3d base = frame_.pointToBase(rest);
  for (int i = 0; i < 3; ++i)
    if (base[i] < limits_.box_min[i] || base[i] > limits_.box_max[i])
      throw params_.at("limits").errorAt(
          "workspace_min", "the contact's rest position is outside the workspace box (base frame)",
          "ur");
}

void UrActuator::start() {
  client_ = std::make_unique<RtdeClient>(*context_.logger, label_);
  client_->open(rtde_, inputNames());
  const std::optional<ArmState> first =
      client_->waitFor([](const ArmState&) { return true; }, rtde_.connect_timeout_s);
  if (!first)
    throw RuntimeFault(label_ + ": no RTDE state: " + client_->fault().value_or("timed out"));
  if (auto unsafe = safetyFault(first->safety_mode, first->safety_status_bits))
    throw RuntimeFault(label_ + ": the arm cannot move: " + *unsafe);
  if (first->robot_mode != kRobotModeRunning)
    throw RuntimeFault(label_ + ": the arm is not ready: " + robotModeName(first->robot_mode) +
                       " (power it on and release the brakes)");
  const Eigen::Vector3d tcp(first->tcp_pose[0], first->tcp_pose[1], first->tcp_pose[2]);
  const Eigen::Vector3d expected = frame_.pointToBase(rest_);
  if ((tcp - expected).norm() > rest_tolerance_)
    throw RuntimeFault(label_ + ": the TCP is " + metres((tcp - expected).norm()) +
                       " from the contact's rest position (rest_tolerance " +
                       metres(rest_tolerance_) + "): check tissue_to_base and the arm's pose");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    target_ = tcp;
    orientation_ = {first->tcp_pose[3], first->tcp_pose[4], first->tcp_pose[5]};
    if (!sendLocked(FollowMode::Hold)) throw RuntimeFault(label_ + ": cannot write registers");
  }
  sendScript(rtde_.host, script_port_, followerProgram(program_), rtde_.connect_timeout_s);
  const std::optional<ArmState> playing =
      client_->waitFor([](const ArmState& s) { return s.runtime_state == kRuntimePlaying; },
                       rtde_.connect_timeout_s);
  if (!playing)
    throw RuntimeFault(label_ + ": the URScript program did not start (runtime_state " +
                       std::to_string(client_->latest().runtime_state) +
                       "; is the arm in Remote Control mode?)");
  started_ = true;
  context_.logger->info(label_, "following; controller " +
                                    std::to_string(client_->controllerVersion().major) + "." +
                                    std::to_string(client_->controllerVersion().minor));
}

bool UrActuator::sendLocked(FollowMode mode) noexcept {
  if (!client_) return false;
  std::vector<FieldValue> values(8);
  values[0].integer = ++heartbeat_;
  values[1].integer = static_cast<int>(mode);
  for (int i = 0; i < 3; ++i) values[2 + i].reals[0] = target_[i];
  for (int i = 0; i < 3; ++i) values[5 + i].reals[0] = orientation_[i];
  return client_->send(values);
}

ActuatorStatus UrActuator::health() const {
  if (!client_) return {false, label_ + ": not started"};
  if (auto lost = client_->fault()) return {false, label_ + ": " + *lost};
  const ArmState s = client_->latest();
  if (auto unsafe = safetyFault(s.safety_mode, s.safety_status_bits))
    return {false, label_ + ": " + *unsafe};
  if (s.robot_mode != kRobotModeRunning)
    return {false, label_ + ": " + robotModeName(s.robot_mode)};
  if (started_ && s.runtime_state != kRuntimePlaying)
    return {false, label_ + ": the URScript program is not running (runtime_state " +
                       std::to_string(s.runtime_state) + ")"};
  return {};
}

ActuatorStatus UrActuator::command(const Vector& displacement) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!refusal_.empty()) return {false, refusal_};
  if (stopped_) return {false, label_ + ": stopped"};
  if (ActuatorStatus h = health(); !h.ok) return h;
  const Eigen::Vector3d to = target_ + frame_.displacementToBase(displacement);
  if (auto broken = checkMotion(limits_, target_, to, velocity_, context_.dt)) {
    refusal_ = label_ + ": refused command: " + *broken;
    stopped_ = true;
    sendLocked(FollowMode::Stop);
    return {false, refusal_};
  }
  velocity_ = (to - target_) / context_.dt;
  target_ = to;
  if (!sendLocked(FollowMode::Follow)) {
    ActuatorStatus h = health();
    if (h.ok) h = {false, label_ + ": the command could not be sent"};
    return h;
  }
  return {};
}

Vector UrActuator::toolPositions() const {
  if (!client_) return rest_;
  const ArmState s = client_->latest();
  if (s.sequence == 0) return rest_;
  return frame_.pointFromBase(Eigen::Vector3d(s.tcp_pose[0], s.tcp_pose[1], s.tcp_pose[2]));
}

ActuatorStatus UrActuator::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!refusal_.empty()) return {false, refusal_};
  return health();
}

void UrActuator::stop() noexcept {
  stopped_ = true;
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    sendLocked(FollowMode::Stop);
  } catch (...) {
  }
}

Eigen::Vector3d UrActuator::target() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return target_;
}

}  // namespace softafford::ur
