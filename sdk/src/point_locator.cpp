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

constexpr double kCellMargin = 1e-9;  // relative to the cell size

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

/// The element nearest to a point among those considered.
struct Nearest {
  Candidate best;
  int element = -1;

  void consider(const Mesh& mesh, int e, const Vector3d& p) {
    std::array<Vector3d, 4> x;
    for (int a = 0; a < mesh.nodesPerElement(); ++a)
      x[a] = detail::nodePosition3(mesh, mesh.elements(e, a));
    Candidate c;
    if (mesh.element_type == ElementType::Tetrahedron) {
      c = againstSimplex<3>(p, x);
    } else if (mesh.dimension == 2) {
      c = againstSimplex<2>(p, x);
    } else {
      const auto w = closestOnTriangle(p, x[0], x[1], x[2]);
      c.weights = {w[0], w[1], w[2], 0};
      c.score = (p - (w[0] * x[0] + w[1] * x[1] + w[2] * x[2])).norm();
    }
    if (c.score < best.score) {
      best = c;
      element = e;
    }
  }

  bool finish(const Mesh& mesh, double tolerance, EmbeddedPoint& out) const {
    if (element < 0 || !(best.score <= tolerance)) return false;
    const int k = mesh.nodesPerElement();
    out.nodes.clear();
    out.weights.clear();
    double sum = 0;
    for (int a = 0; a < k; ++a) sum += std::max(0.0, best.weights[a]);
    for (int a = 0; a < k; ++a) {
      out.nodes.push_back(mesh.elements(element, a));
      out.weights.push_back(std::max(0.0, best.weights[a]) / sum);
    }
    return true;
  }
};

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
  // The cell size is the elements' mean bounding-box extent (so an element overlaps about 8
  // cells at most) but no smaller than one element per cell on average.
  const int k_nodes = mesh.nodesPerElement();
  const auto elementBox = [&](int e, Vector3d& elo, Vector3d& ehi) {
    elo = ehi = detail::nodePosition3(mesh, mesh.elements(e, 0));
    for (int a = 1; a < k_nodes; ++a) {
      const Vector3d x = detail::nodePosition3(mesh, mesh.elements(e, a));
      elo = elo.cwiseMin(x);
      ehi = ehi.cwiseMax(x);
    }
  };
  double mean_extent = 0;
  for (int e = 0; e < elements; ++e) {
    Vector3d elo, ehi;
    elementBox(e, elo, ehi);
    mean_extent += (ehi - elo).maxCoeff() / elements;
  }
  double spanned = 1.0;
  int axes = 0;
  for (int k = 0; k < 3; ++k)
    if (extent[k] > 1e-12 * diagonal) {
      spanned *= extent[k];
      ++axes;
    }
  double size = axes == 0 ? 1.0 : std::pow(spanned / elements, 1.0 / axes);
  if (mean_extent > size) size = mean_extent;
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

  // Each element is listed in the cells its bounding box overlaps, shrunk by kCellMargin
  // cell sizes so that a box ending on a cell boundary is not listed in the next cell too;
  // queries pad their range by twice that margin.
  const auto forCells = [&](int e, auto&& visit) {
    Vector3d elo, ehi;
    elementBox(e, elo, ehi);
    int r[6];
    for (int k = 0; k < 3; ++k) {
      r[k] = cellOf(elo[k], k);
      r[k + 3] = std::max(r[k], cellOf(ehi[k] - kCellMargin * cell_size_[k], k));
    }
    for (int z = r[2]; z <= r[5]; ++z)
      for (int y = r[1]; y <= r[4]; ++y)
        for (int x = r[0]; x <= r[3]; ++x) visit((z * cells_[1] + y) * cells_[0] + x);
  };
  const int total = cells_.prod();
  cell_start_.assign(total + 1, 0);
  for (int e = 0; e < elements; ++e) forCells(e, [&](int c) { ++cell_start_[c + 1]; });
  for (int c = 0; c < total; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_elements_.resize(cell_start_[total]);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int e = 0; e < elements; ++e) forCells(e, [&](int c) { cell_elements_[fill[c]++] = e; });
}

int PointLocator::cellOf(double x, int axis) const {
  const double c = std::floor((x - lower_[axis]) / cell_size_[axis]);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cells_[axis] - 1)));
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
    if (p[k] + tolerance < lower_[k] || p[k] - tolerance > upper_[k]) return false;
    const double pad = std::max(tolerance, 2 * kCellMargin * cell_size_[k]);
    range[k] = cellOf(p[k] - pad, k);
    range[k + 3] = cellOf(p[k] + pad, k);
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

  Nearest nearest;
  for (int e : candidates) nearest.consider(mesh_, e, p);
  return nearest.finish(mesh_, tolerance, out);
}

bool embedPoint(const Mesh& mesh, const Vector& point, EmbeddedPoint& out, double tolerance) {
  // One point: a scan with a bounding-box test is cheaper than building a PointLocator.
  if (point.size() != mesh.dimension)
    throw std::invalid_argument("embedPoint: point has " + std::to_string(point.size()) +
                                " coordinates, the mesh is " + std::to_string(mesh.dimension) +
                                "D");
  if (!point.allFinite() || !(tolerance >= 0)) return false;
  Vector3d p = Vector3d::Zero();
  p.head(mesh.dimension) = point;
  const Vector3d lo = p.array() - tolerance, hi = p.array() + tolerance;
  Nearest nearest;
  const int k = mesh.nodesPerElement();
  for (int e = 0; e < mesh.elementCount(); ++e) {
    Vector3d elo = detail::nodePosition3(mesh, mesh.elements(e, 0)), ehi = elo;
    for (int a = 1; a < k; ++a) {
      const Vector3d x = detail::nodePosition3(mesh, mesh.elements(e, a));
      elo = elo.cwiseMin(x);
      ehi = ehi.cwiseMax(x);
    }
    if ((ehi.array() >= lo.array()).all() && (elo.array() <= hi.array()).all())
      nearest.consider(mesh, e, p);
  }
  return nearest.finish(mesh, tolerance, out);
}

}  // namespace softafford
