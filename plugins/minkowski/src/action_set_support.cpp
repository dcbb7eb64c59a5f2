#include "action_set_support.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace softafford::minkowski {
namespace {

/// The outward part A = B_r ∩ {N u <= b}: the support point by enumeration of active sets.
/// A maximiser of a linear function over the compact convex A satisfies KKT with some active
/// set S of planes (|S| <= d, independent normals) and possibly the sphere. On the affine set
/// {N_S u = b_S} with minimum-norm point p0 and null-space projector P, the sphere is a
/// circle / point pair of radius rho = sqrt(r^2 - |p0|^2) about p0, and the KKT point with
/// the sphere active is p0 + rho P c / |P c|. Candidates: r c/|c|; for every S, p0 (the
/// vertex when |S| = d), p0 + rho P c/|Pc|, and p0 +- rho e along a null-space basis (the
/// degenerate c in span(N_S), where the value is constant on the face); and 0 (b >= 0).
/// The best feasible candidate is the maximiser.
class OutwardPart {
 public:
  OutwardPart(const ActionSet& set, int d) : set_(set), d_(d) {
    const double scale = std::max(set.radius, 1e-300);
    tolerance_ = 1e-12 * scale;
  }

  SupportPoint maximise(const Vector& c) const {
    best_ = {Vector::Zero(d_), 0.0};
    const double norm = c.norm();
    if (norm > 0.0 && set_.radius > 0.0) consider(c, set_.radius / norm * c);
    const int m = static_cast<int>(set_.halfspace_normals.size());
    std::vector<int> subset;
    for (int a = 0; a < m; ++a) {
      subset = {a};
      activeSet(c, subset);
      for (int b = a + 1; b < m && d_ >= 2; ++b) {
        subset = {a, b};
        activeSet(c, subset);
        for (int e = b + 1; e < m && d_ >= 3; ++e) {
          subset = {a, b, e};
          activeSet(c, subset);
        }
      }
    }
    return best_;
  }

 private:
  void activeSet(const Vector& c, const std::vector<int>& subset) const {
    const int s = static_cast<int>(subset.size());
    Matrix normals(s, d_);
    Vector offsets(s);
    for (int k = 0; k < s; ++k) {
      normals.row(k) = set_.halfspace_normals[subset[k]].transpose();
      offsets(k) = set_.offset(subset[k]);
    }
    const Eigen::JacobiSVD<Matrix> svd(normals, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vector& sigma = svd.singularValues();
    if (sigma(s - 1) <= 1e-12 * sigma(0)) return;  // dependent normals: a smaller S covers it
    const Vector p0 = svd.solve(offsets);          // minimum-norm point of {N_S u = b_S}
    const double slack = set_.radius * set_.radius - p0.squaredNorm();
    if (slack < -2.0 * tolerance_ * set_.radius) return;  // the affine set misses the ball
    consider(c, p0);
    if (s == d_) return;
    const double rho = std::sqrt(std::max(slack, 0.0));
    const Matrix null_basis = svd.matrixV().rightCols(d_ - s);
    const Vector projected = null_basis * (null_basis.transpose() * c);
    const double projected_norm = projected.norm();
    if (projected_norm > 1e-14 * c.norm()) consider(c, p0 + rho / projected_norm * projected);
    for (int k = 0; k < d_ - s; ++k) {
      consider(c, p0 + rho * null_basis.col(k));
      consider(c, p0 - rho * null_basis.col(k));
    }
  }

  void consider(const Vector& c, const Vector& u) const {
    if (u.norm() > set_.radius + tolerance_) return;
    for (std::size_t k = 0; k < set_.halfspace_normals.size(); ++k) {
      const Vector& n = set_.halfspace_normals[k];
      if (n.dot(u) > set_.offset(k) + tolerance_ * n.norm()) return;
    }
    const double value = c.dot(u);
    if (value > best_.value) best_ = {u, value};
  }

  const ActionSet& set_;
  int d_;
  double tolerance_;
  mutable SupportPoint best_;
};

}  // namespace

SupportPoint supportPoint(const ActionSet& set, const Vector& c) {
  const int d = static_cast<int>(c.size());
  for (const Vector& n : set.halfspace_normals)
    if (n.size() != d)
      throw std::invalid_argument("action set: a half-space normal has " +
                                  std::to_string(n.size()) + " components, expected " +
                                  std::to_string(d));
  const double norm = c.norm();
  SupportPoint best{Vector::Zero(d), 0.0};
  if (norm == 0.0) return best;
  if (set.halfspace_normals.empty()) {
    const double radius = std::max(set.radius, set.inward_radius);
    return {radius / norm * c, radius * norm};
  }
  best = OutwardPart(set, d).maximise(c);
  if (set.inward_radius * norm > best.value)
    best = {set.inward_radius / norm * c, set.inward_radius * norm};
  return best;
}

std::vector<Vector> sampleDirections(int dimension, int vertex_count) {
  std::vector<Vector> directions;
  directions.reserve(vertex_count);
  if (dimension == 2) {
    for (int k = 0; k < vertex_count; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / vertex_count;
      directions.push_back(Vector2(std::cos(angle), std::sin(angle)));
    }
    return directions;
  }
  // Fibonacci lattice: z uniform in (-1, 1) at cell midpoints, golden-angle longitude.
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < vertex_count; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / vertex_count;
    const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double longitude = golden_angle * k;
    directions.push_back(Vector3(ring * std::cos(longitude), ring * std::sin(longitude), z));
  }
  return directions;
}

std::vector<Vector> supportPoints(const ActionSet& set, const std::vector<Vector>& directions) {
  std::vector<Vector> points;
  points.reserve(directions.size());
  for (const Vector& direction : directions) points.push_back(supportPoint(set, direction).point);
  return points;
}

double supportGapBound2(const std::vector<Vector>& support_points) {
  const std::size_t k = support_points.size();
  double longest = 0.0;
  for (std::size_t i = 0; i < k; ++i)
    longest = std::max(longest, (support_points[(i + 1) % k] - support_points[i]).norm());
  return 0.5 * longest * std::tan(std::numbers::pi / static_cast<double>(k));
}

}  // namespace softafford::minkowski
