#include "arm_frame.hpp"

namespace softafford::ur {

ArmFrame::ArmFrame(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                   int dimension, const Eigen::Vector3d& plane_origin,
                   const Eigen::Vector3d& plane_x, const Eigen::Vector3d& plane_y)
    : rotation_(rotation),
      translation_(translation),
      dimension_(dimension),
      origin_(plane_origin),
      x_(plane_x),
      y_(plane_y) {}

Eigen::Vector3d ArmFrame::liftDirection(const Vector& v) const {
  if (dimension_ == 2) return v[0] * x_ + v[1] * y_;
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d ArmFrame::pointToBase(const Vector& point) const {
  const Eigen::Vector3d tissue =
      dimension_ == 2 ? Eigen::Vector3d(origin_ + liftDirection(point)) : liftDirection(point);
  return rotation_ * tissue + translation_;
}

Eigen::Vector3d ArmFrame::displacementToBase(const Vector& displacement) const {
  return rotation_ * liftDirection(displacement);
}

Vector ArmFrame::pointFromBase(const Eigen::Vector3d& base) const {
  const Eigen::Vector3d tissue = rotation_.transpose() * (base - translation_);
  if (dimension_ == 3) return tissue;
  Vector out(2);
  out << (tissue - origin_).dot(x_), (tissue - origin_).dot(y_);
  return out;
}

}  // namespace softafford::ur
