// The frames of one arm: the pipeline's tissue frame and the arm's base frame.
//
// base_point = R * tissue_point + t (R, t from the config: `tissue_to_base`). A 2D pipeline's
// point (u, v) is the tissue-frame point origin + u * x_axis + v * y_axis of the configured
// `plane` (orthonormal axes); a 3D pipeline's points are tissue-frame points. Metres.
#pragma once

#include <Eigen/Dense>

#include "softafford/types.hpp"

namespace softafford::ur {

class ArmFrame {
 public:
  ArmFrame() = default;
  /// `rotation`: proper rotation (checked by the caller), `translation` m, `dimension` 2 or 3.
  ArmFrame(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation, int dimension,
           const Eigen::Vector3d& plane_origin, const Eigen::Vector3d& plane_x,
           const Eigen::Vector3d& plane_y);
  int dimension() const { return dimension_; }
  /// A pipeline point (dimension entries) in the base frame.
  Eigen::Vector3d pointToBase(const Vector& point) const;
  /// A pipeline displacement (dimension entries) in the base frame.
  Eigen::Vector3d displacementToBase(const Vector& displacement) const;
  /// A base-frame point as a pipeline point (2D: projected onto the plane).
  Vector pointFromBase(const Eigen::Vector3d& base) const;

 private:
  Eigen::Vector3d liftDirection(const Vector& v) const;
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
  int dimension_ = 3;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero(), x_ = Eigen::Vector3d::UnitX(),
                  y_ = Eigen::Vector3d::UnitY();
};

}  // namespace softafford::ur
