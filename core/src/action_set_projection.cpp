#include "action_set_projection.hpp"

namespace softafford::core {
namespace {

Vector clampNorm(const Vector& u, double radius) {
  const double norm = u.norm();
  return norm > radius ? Vector(u * (radius / norm)) : u;
}

Vector projectOutwardPart(const ActionSet& set, Vector v) {
  constexpr int kRounds = 50;
  for (int round = 0; round < kRounds; ++round) {
    for (std::size_t k = 0; k < set.halfspace_normals.size(); ++k) {
      const Vector& n = set.halfspace_normals[k];
      const double excess = n.dot(v) - set.offset(k);
      if (excess > 0) v -= (excess / n.squaredNorm()) * n;
    }
    v = clampNorm(v, set.radius);
    if (set.contains(v, 1e-15)) break;
  }
  return v;
}

}  // namespace

Vector projectOntoActionSet(const ActionSet& set, const Vector& u) {
  if (set.contains(u)) return u;
  const Vector outward = projectOutwardPart(set, u);
  if (!(set.inward_radius > 0)) return outward;
  const Vector inward = clampNorm(u, set.inward_radius);
  return (inward - u).norm() < (outward - u).norm() ? inward : outward;
}

}  // namespace softafford::core
