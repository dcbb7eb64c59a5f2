// The outward half-ball action set the minkowski tests build (setup.md's candidates).
#pragma once

#include "softafford/action_set.hpp"

namespace softafford::minkowski {

/// ||u|| <= radius with n . u <= 0 for n = inward_normal, union the ball of inward_radius.
inline ActionSet halfBall(double radius, const Vector& inward_normal, double inward_radius = 0.0) {
  ActionSet set;
  set.radius = radius;
  set.halfspace_normals = {inward_normal};
  set.inward_radius = inward_radius;
  return set;
}

}  // namespace softafford::minkowski
