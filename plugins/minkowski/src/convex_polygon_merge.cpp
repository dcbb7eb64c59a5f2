// The Minkowski sum of two convex polygons by merging their edges by angle (no CGAL).
#include <cstddef>
#include <stdexcept>

#include "convex_sets.hpp"

namespace softafford::minkowski {
namespace {

/// Index of the lowest vertex (smallest y, then smallest x): where the edge angles start.
std::size_t lowest(const std::vector<Vector>& v) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < v.size(); ++k)
    if (v[k](1) < v[best](1) || (v[k](1) == v[best](1) && v[k](0) < v[best](0))) best = k;
  return best;
}

double cross(const Vector& a, const Vector& b) {
  return a(0) * b(1) - a(1) * b(0);
}

}  // namespace

ConvexSet mergePolygons(const ConvexSet& a, const ConvexSet& b) {
  if (a.dimension != 2 || b.dimension != 2 || a.vertices.size() < 3 || b.vertices.size() < 3)
    throw std::invalid_argument("mergePolygons: two polygons of at least 3 vertices");
  const std::size_t n = a.vertices.size(), m = b.vertices.size();
  const std::size_t i0 = lowest(a.vertices), j0 = lowest(b.vertices);
  auto P = [&](std::size_t i) -> const Vector& { return a.vertices[(i0 + i) % n]; };
  auto Q = [&](std::size_t j) -> const Vector& { return b.vertices[(j0 + j) % m]; };
  ConvexSet sum{2, {}, 0.0};
  sum.vertices.reserve(n + m);
  std::size_t i = 0, j = 0;
  // Both edge sequences turn counter-clockwise once from the lowest vertex: take the edge of
  // smaller angle next (both when parallel), n + m edges in all.
  while (i < n || j < m) {
    sum.vertices.push_back(P(i) + Q(j));
    const double turn = i < n && j < m ? cross(P(i + 1) - P(i), Q(j + 1) - Q(j)) : 0.0;
    if (j == m || (i < n && turn > 0.0)) {
      ++i;
    } else if (i == n || turn < 0.0) {
      ++j;
    } else {
      ++i, ++j;
    }
  }
  for (std::size_t k = 0; k < sum.vertices.size(); ++k)
    sum.measure += cross(sum.vertices[k], sum.vertices[(k + 1) % sum.vertices.size()]);
  sum.measure *= 0.5;
  return sum;
}

}  // namespace softafford::minkowski
