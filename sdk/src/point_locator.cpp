// PointLocator: bounding-box grid over the elements and the per-element closest point.
#include "softafford/point_locator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mesh_geometry.hpp"

namespace softafford {
namespace {

using Eigen::Vector3d;

struct Candidate {
  double score = std::numeric_limits<double>::infinity();  ///< < 0: depth inside; else distance
  std::array<double, 4> weights = {0, 0, 0, 0};
};

/// Barycentric coordinates of the point of triangle (a, b, c) closest to p (Ericson,
/// Real-Time Collision Detection, sec. 5.1.5).
std::array<double, 3> closestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                                        const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denominator = 1 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return {1 - v - w, v, w};
}

/// A point p against a simplex with k = d + 1 vertices (planar triangle or tet): barycentric
/// coordinates if p is inside, else the closest point on the boundary faces.
template <int D>
Candidate againstSimplex(const Vector3d& p, const std::array<Vector3d, 4>& x) {
  using MatrixD = Eigen::Matrix<double, D, D>;
  using VectorD = Eigen::Matrix<double, D, 1>;
  MatrixD edges;
  for (int i = 0; i < D; ++i) edges.col(i) = (x[i + 1] - x[0]).template head<D>();
  bool invertible = false;
  double determinant = 0;
  MatrixD inverse;
  edges.computeInverseAndDetWithCheck(inverse, determinant, invertible, 0.0);
  Candidate out;
  if (!invertible || !std::isfinite(determinant)) return out;
  const VectorD local = inverse * (p - x[0]).template head<D>();
  double depth = std::numeric_limits<double>::infinity();
  out.weights[0] = 1 - local.sum();
  depth = std::min(depth, out.weights[0] / inverse.colwise().sum().norm());
  for (int i = 0; i < D; ++i) {
    out.weights[i + 1] = local[i];
    depth = std::min(depth, local[i] / inverse.row(i).norm());
  }
  if (depth >= 0) {
    out.score = -depth;
    return out;
  }
  // Outside: the closest point lies on one of the faces (edges in 2D, as degenerate
  // triangles with a repeated vertex).
  out.score = std::numeric_limits<double>::infinity();
  for (int skip = 0; skip <= D; ++skip) {
    std::array<int, 3> face;
    int f = 0;
    for (int i = 0; i <= D; ++i)
      if (i != skip) face[f++] = i;
    if (D == 2) face[2] = face[1];
    const auto w = closestOnTriangle(p, x[face[0]], x[face[1]], x[face[2]]);
    const Vector3d q = w[0] * x[face[0]] + w[1] * x[face[1]] + w[2] * x[face[2]];
    const double distance = (p - q).norm();
    if (distance < out.score) {
      out.score = distance;
      out.weights = {0, 0, 0, 0};
      for (int i = 0; i < 3; ++i) out.weights[face[i]] += w[i];
    }
  }
  return out;
}

}  // namespace

PointLocator::PointLocator(const Mesh& mesh) : mesh_(mesh), dimension_(mesh.dimension) {
  const int n = mesh.nodeCount();
  const int elements = mesh.elementCount();
  if (n == 0 || elements == 0) {
    cell_start_.assign(2, 0);
    return;
  }
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d hi = -lo;
  for (int i = 0; i < n; ++i) {
    const Vector3d x = detail::nodePosition3(mesh, i);
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const Vector3d extent = hi - lo;
  const double diagonal = extent.norm();
  // Cell size for about one element per cell, over the axes the mesh actually spans.
  double spanned = 1.0;
  int axes = 0;
  for (int k = 0; k < 3; ++k)
    if (extent[k] > 1e-12 * diagonal) spanned *= extent[k], ++axes;
  double size = axes == 0 ? 1.0 : std::pow(spanned / elements, 1.0 / axes);
  for (;;) {
    double total = 1;
    for (int k = 0; k < 3; ++k) {
      cells_[k] = extent[k] > 1e-12 * diagonal
                      ? static_cast<int>(std::clamp(std::ceil(extent[k] / size), 1.0, 1024.0))
                      : 1;
      total *= cells_[k];
    }
    if (total <= 4.0 * elements + 8) break;
    size *= 2;
  }
  lower_ = lo;
  upper_ = hi;
  for (int k = 0; k < 3; ++k) cell_size_[k] = cells_[k] > 1 ? extent[k] / cells_[k] : 1.0;

  const auto cellOf = [&](double x, int k) {
    const double c = std::floor((x - lower_[k]) / cell_size_[k]);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cells_[k] - 1)));
  };
  const int total = cells_.prod();
  cell_start_.assign(total + 1, 0);
  std::vector<std::array<int, 6>> ranges(elements);
  for (int e = 0; e < elements; ++e) {
    Vector3d elo = Vector3d::Constant(std::numeric_limits<double>::infinity()), ehi = -elo;
    for (int a = 0; a < mesh.nodesPerElement(); ++a) {
      const Vector3d x = detail::nodePosition3(mesh, mesh.elements(e, a));
      elo = elo.cwiseMin(x);
      ehi = ehi.cwiseMax(x);
    }
    auto& r = ranges[e];
    for (int k = 0; k < 3; ++k) r[k] = cellOf(elo[k], k), r[k + 3] = cellOf(ehi[k], k);
    for (int z = r[2]; z <= r[5]; ++z)
      for (int y = r[1]; y <= r[4]; ++y)
        for (int x = r[0]; x <= r[3]; ++x) ++cell_start_[(z * cells_[1] + y) * cells_[0] + x + 1];
  }
  for (int c = 0; c < total; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_elements_.resize(cell_start_[total]);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int e = 0; e < elements; ++e) {
    const auto& r = ranges[e];
    for (int z = r[2]; z <= r[5]; ++z)
      for (int y = r[1]; y <= r[4]; ++y)
        for (int x = r[0]; x <= r[3]; ++x)
          cell_elements_[fill[(z * cells_[1] + y) * cells_[0] + x]++] = e;
  }
}

bool PointLocator::locate(const Vector& point, EmbeddedPoint& out, double tolerance) const {
  if (point.size() != dimension_)
    throw std::invalid_argument("PointLocator::locate: point has " + std::to_string(point.size()) +
                                " coordinates, the mesh is " + std::to_string(dimension_) + "D");
  if (cell_elements_.empty() || !point.allFinite() || !(tolerance >= 0)) return false;
  Vector3d p = Vector3d::Zero();
  p.head(dimension_) = point;
  int range[6];
  for (int k = 0; k < 3; ++k) {
    const double lo = std::floor((p[k] - tolerance - lower_[k]) / cell_size_[k]);
    const double hi = std::floor((p[k] + tolerance - lower_[k]) / cell_size_[k]);
    if (p[k] + tolerance < lower_[k] || p[k] - tolerance > upper_[k]) return false;
    range[k] = static_cast<int>(std::clamp(lo, 0.0, cells_[k] - 1.0));
    range[k + 3] = static_cast<int>(std::clamp(hi, 0.0, cells_[k] - 1.0));
  }
  std::vector<int> candidates;
  for (int z = range[2]; z <= range[5]; ++z)
    for (int y = range[1]; y <= range[4]; ++y)
      for (int x = range[0]; x <= range[3]; ++x) {
        const int c = (z * cells_[1] + y) * cells_[0] + x;
        candidates.insert(candidates.end(), cell_elements_.begin() + cell_start_[c],
                          cell_elements_.begin() + cell_start_[c + 1]);
      }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

  Candidate best;
  int best_element = -1;
  const int k = mesh_.nodesPerElement();
  for (int e : candidates) {
    std::array<Vector3d, 4> x;
    for (int a = 0; a < k; ++a) x[a] = detail::nodePosition3(mesh_, mesh_.elements(e, a));
    Candidate c;
    if (mesh_.element_type == ElementType::Tetrahedron) {
      c = againstSimplex<3>(p, x);
    } else if (dimension_ == 2) {
      c = againstSimplex<2>(p, x);
    } else {
      const auto w = closestOnTriangle(p, x[0], x[1], x[2]);
      c.weights = {w[0], w[1], w[2], 0};
      c.score = (p - (w[0] * x[0] + w[1] * x[1] + w[2] * x[2])).norm();
    }
    if (c.score < best.score) {
      best = c;
      best_element = e;
    }
  }
  if (best_element < 0 || !(best.score <= tolerance)) return false;
  out.nodes.clear();
  out.weights.clear();
  double sum = 0;
  for (int a = 0; a < k; ++a) sum += std::max(0.0, best.weights[a]);
  for (int a = 0; a < k; ++a) {
    out.nodes.push_back(mesh_.elements(best_element, a));
    out.weights.push_back(std::max(0.0, best.weights[a]) / sum);
  }
  return true;
}

}  // namespace softafford
