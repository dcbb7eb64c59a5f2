// The exact support function of an ActionSet (action_set.hpp), and its K-vertex polygon
// (d = 2) or polytope (d = 3) approximation.
//
// G = (B_r ∩ {n_k . u <= b_k}) ∪ B_rho (rho = inward_radius). G is not convex in general
// (the inward ball may stick out of the half-spaces); everything here is of its convex hull,
// whose support function equals G's: h_G(c) = max_{u in G} c . u.
#pragma once

#include <vector>

#include "softafford/action_set.hpp"
#include "softafford/types.hpp"

namespace softafford::minkowski {

/// A maximiser u* in G of c . u (d = c.size()) and its value h_G(c) = c . u* (m times the
/// unit of c). Exact up to rounding: see supportPoint() in the .cpp for the enumeration.
struct SupportPoint {
  Vector point;
  double value = 0.0;
};

/// The support point of `set` in direction `c` (any length; c = 0 gives u* = 0, value 0).
/// Throws std::invalid_argument when a normal's size differs from c's.
SupportPoint supportPoint(const ActionSet& set, const Vector& c);

/// h_G(c).
inline double supportValue(const ActionSet& set, const Vector& c) {
  return supportPoint(set, c).value;
}

/// The unit directions of the approximation: d = 2, K angles 2 pi k / K; d = 3, K points of
/// a Fibonacci lattice on the sphere (nearly uniform).
std::vector<Vector> sampleDirections(int dimension, int vertex_count);

/// The support points of `set` in `directions` (duplicates kept: a corner of G is the
/// support point of a whole cone of directions). Their convex hull P is inscribed in hull(G)
/// and has at most K vertices.
std::vector<Vector> supportPoints(const ActionSet& set, const std::vector<Vector>& directions);

/// For d = 2 and the K equally spaced directions: an upper bound on
/// max_{|c| = 1} h_G(c) - h_P(c), (L_max / 2) tan(pi / K) with L_max the largest distance
/// between support points of adjacent directions (the gap lies in the triangle that the two
/// supporting lines cut off the chord, of base angles summing to 2 pi / K). For a mapped set
/// J G, the gap in direction c is at most |J^T c| times this bound.
double supportGapBound2(const std::vector<Vector>& support_points);

}  // namespace softafford::minkowski
