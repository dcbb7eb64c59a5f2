// ActionSet: the displacements allowed at one contact in one step, G(q_c) (paper eq. 19).
//
// One definition for the whole project: the affordance metrics map it through Jacobians,
// the MPC uses it as its admissible set, the safety filter enforces it.
#pragma once

#include <cstddef>
#include <vector>

#include "softafford/types.hpp"

namespace softafford {

/// Vectors of size d (2 or 3), in the tissue (world) frame, m.
///
/// The set is the union of two parts:
/// - the outward part: the ball ||u|| <= radius intersected with every half-space
///   n_k . u <= b_k (b_k = halfspace_offsets[k] in m times |n_k|, 0 when the offsets are
///   empty; b_k >= 0, so that standing still is allowed). One normal pointing into the
///   tissue with b = 0 gives the outward half-ball of setup.md's candidates;
/// - the inward ball ||u|| <= inward_radius (0: none), the "outward radius with a smaller
///   inward one" of a candidate that may also push a little.
/// Without half-spaces the set is the ball of max(radius, inward_radius).
struct ActionSet {
  double radius = 0.0;                    ///< m
  std::vector<Vector> halfspace_normals;  ///< n_k (d), any non-zero length
  std::vector<double> halfspace_offsets;  ///< b_k, empty or one per normal
  double inward_radius = 0.0;             ///< m, <= radius

  /// b_k (0 when no offsets are given).
  double offset(std::size_t k) const {
    return halfspace_offsets.empty() ? 0.0 : halfspace_offsets[k];
  }

  /// Whether u (d) is in the set, within `tolerance` (m).
  bool contains(const Vector& u, double tolerance = 0.0) const {
    const double norm = u.norm();
    if (norm <= inward_radius + tolerance) return true;
    if (norm > radius + tolerance) return false;
    for (std::size_t k = 0; k < halfspace_normals.size(); ++k) {
      const Vector& n = halfspace_normals[k];
      if (n.dot(u) > offset(k) + tolerance * n.norm()) return false;
    }
    return true;
  }
};

}  // namespace softafford
