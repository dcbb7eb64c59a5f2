// The project's one CGAL translation unit (see convex_sets.hpp).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/minkowski_sum_2.h>

#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "convex_sets.hpp"

namespace softafford::minkowski {
namespace {

using InexactKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;

/// Rank of the centred points (0..d) and the principal axes (columns of `axes`, by
/// decreasing spread), from the eigen-decomposition of their d x d scatter matrix: flat when
/// a spread (standard deviation) is below 1e-6 of the largest (the scatter's round-off is
/// about 1e-16 of its largest eigenvalue, so flatter sets cannot be told apart anyway).
int affineRank(const std::vector<Vector>& points, int d, Vector& centroid, Matrix& axes) {
  centroid = Vector::Zero(d);
  for (const Vector& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Matrix scatter = Matrix::Zero(d, d);
  for (const Vector& p : points) scatter.noalias() += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(scatter);
  axes = eigen.eigenvectors().rowwise().reverse();
  const Vector spread = eigen.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
  if (spread(0) <= 0.0) return 0;
  int rank = 0;
  for (Index k = 0; k < d; ++k)
    if (spread(k) > 1e-6 * spread(0)) ++rank;
  return rank;
}

ConvexSet extremesAlong(const std::vector<Vector>& points, int d, const Vector& axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  Vector lo_point, hi_point;
  for (const Vector& p : points) {
    const double t = axis.dot(p);
    if (t < lo) lo = t, lo_point = p;
    if (t > hi) hi = t, hi_point = p;
  }
  return {d, {lo_point, hi_point}, d == 1 ? hi - lo : 0.0};
}

std::vector<Eigen::Vector2d> hull2(const std::vector<Eigen::Vector2d>& points, double& area) {
  std::vector<InexactKernel::Point_2> in, out;
  in.reserve(points.size());
  for (const auto& p : points) in.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));  // counter-clockwise
  std::vector<Eigen::Vector2d> hull;
  for (const auto& p : out) hull.emplace_back(p.x(), p.y());
  area = out.size() >= 3
             ? CGAL::to_double(CGAL::polygon_area_2(out.begin(), out.end(), InexactKernel()))
             : 0.0;
  return hull;
}

ConvexSet hullPlanar(const std::vector<Vector>& points) {
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(points.size());
  for (const Vector& p : points) flat.emplace_back(p(0), p(1));
  ConvexSet set{2, {}, 0.0};
  for (const auto& v : hull2(flat, set.measure)) set.vertices.push_back(v);
  return set;
}

/// Coplanar points in R^3: the polygon in their plane, lifted back; volume 0.
ConvexSet hullCoplanar(const std::vector<Vector>& points, const Vector& centroid,
                       const Matrix& axes) {
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(points.size());
  for (const Vector& p : points) {
    const Vector local = axes.leftCols(2).transpose() * (p - centroid);
    flat.emplace_back(local(0), local(1));
  }
  double area = 0.0;
  ConvexSet set{3, {}, 0.0};
  for (const auto& v : hull2(flat, area)) set.vertices.push_back(centroid + axes.leftCols(2) * v);
  return set;
}

ConvexSet hullSolid(const std::vector<Vector>& points, const Vector& centroid) {
  using Point = InexactKernel::Point_3;
  std::vector<Point> in;
  in.reserve(points.size());
  for (const Vector& p : points) in.emplace_back(p(0), p(1), p(2));
  CGAL::Surface_mesh<Point> mesh;
  CGAL::convex_hull_3(in.begin(), in.end(), mesh);
  ConvexSet set{3, {}, 0.0};
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    set.vertices.push_back(Vector3(p.x(), p.y(), p.z()));
  }
  // Volume: tetrahedra from the centroid to each (triangular, outward) face.
  double volume = 0.0;
  for (auto f : mesh.faces()) {
    std::vector<Vector3> corner;
    for (auto v : mesh.vertices_around_face(mesh.halfedge(f))) {
      const Point& p = mesh.point(v);
      corner.push_back(Vector3(p.x(), p.y(), p.z()) - centroid.head<3>());
    }
    for (std::size_t k = 1; k + 1 < corner.size(); ++k)
      volume += corner[0].dot(corner[k].cross(corner[k + 1])) / 6.0;
  }
  set.measure = std::abs(volume);
  return set;
}

ExactKernel::Point_2 exactPoint(const Vector& v) {
  return {v(0), v(1)};
}

}  // namespace

ConvexSet convexHull(const std::vector<Vector>& points, int dimension) {
  if (points.empty()) throw std::invalid_argument("convex hull of no points");
  if (dimension < 1 || dimension > 3)
    throw std::invalid_argument("convex hull in R^" + std::to_string(dimension));
  for (const Vector& p : points)
    if (p.size() != dimension)
      throw std::invalid_argument("convex hull: a point of size " + std::to_string(p.size()) +
                                  " in R^" + std::to_string(dimension));
  Vector centroid;
  Matrix axes;
  const int rank = affineRank(points, dimension, centroid, axes);
  if (rank == 0) return {dimension, {points.front()}, 0.0};
  if (rank == 1) return extremesAlong(points, dimension, axes.col(0));
  if (dimension == 2) return hullPlanar(points);
  if (rank == 2) return hullCoplanar(points, centroid, axes);
  return hullSolid(points, centroid);
}

ConvexSet minkowskiSum(const ConvexSet& a, const ConvexSet& b, PolygonSum method) {
  if (a.dimension != b.dimension) throw std::invalid_argument("Minkowski sum of mixed dimensions");
  const bool polygons = a.dimension == 2 && a.vertices.size() >= 3 && b.vertices.size() >= 3 &&
                        a.measure > 0.0 && b.measure > 0.0;
  if (polygons && method == PolygonSum::Merge) return mergePolygons(a, b);
  if (polygons) {
    CGAL::Polygon_2<ExactKernel> pa, pb;
    for (const Vector& v : a.vertices) pa.push_back(exactPoint(v));
    for (const Vector& v : b.vertices) pb.push_back(exactPoint(v));
    const auto sum = CGAL::minkowski_sum_2(pa, pb);
    // Rounded to doubles, the exact vertices may repeat or dent by an ulp: the hull of the
    // rounded vertices keeps the result a simple convex polygon for the next sum.
    std::vector<Vector> rounded;
    const auto& outer = sum.outer_boundary();
    for (auto it = outer.vertices_begin(); it != outer.vertices_end(); ++it)
      rounded.push_back(Vector2(CGAL::to_double(it->x()), CGAL::to_double(it->y())));
    return hullPlanar(rounded);
  }
  std::vector<Vector> sums;
  sums.reserve(a.vertices.size() * b.vertices.size());
  for (const Vector& x : a.vertices)
    for (const Vector& y : b.vertices) sums.push_back(x + y);
  return convexHull(sums, a.dimension);
}

double supportValue(const ConvexSet& set, const Vector& direction) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Vector& v : set.vertices) best = std::max(best, direction.dot(v));
  return best;
}

}  // namespace softafford::minkowski
