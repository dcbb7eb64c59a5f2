// Node sets and markers on a mesh, from YAML.
#pragma once

#include <vector>

#include "softafford/mesh.hpp"
#include "softafford/types.hpp"
#include "softafford/value.hpp"

namespace softafford {

/// Resolves a NodeSet value (see ParameterType::NodeSet) against a mesh: explicit indices,
/// `box: {min, max}`, `plane: {point, normal, tolerance}`, `nearest: [..]`, `all: true`, or a
/// list of these (their union). Sorted, unique. Throws ConfigError at the value for an
/// out-of-range index, a wrong-size point, or a selection that matches no node (also for
/// each selector of a union). Nodes on a box's faces are inside (slack 1e-9 * max(1 m, mesh
/// bounding-box diagonal)); a plane's tolerance defaults to 1e-9 m; `nearest` picks the
/// lowest index among equidistant nodes.
NodeList resolveNodeSet(const Mesh& mesh, const Value& node_set);

/// A point on the mesh as a barycentric combination of one element's nodes (paper eq. 4):
/// s = sum_k weights[k] * q[nodes[k]], weights >= 0, sum 1. A node index is the special case
/// of one node with weight 1.
struct EmbeddedPoint {
  std::vector<int> nodes;
  std::vector<double> weights;
};

/// The element containing `point` (rest coordinates, size d) and its barycentric weights.
/// For a surface mesh the point is projected onto the nearest triangle and must lie within
/// `tolerance` (m) of it; for planar and tet meshes a point outside the mesh but within
/// `tolerance` of it is snapped to the closest point of the nearest element (so the weights
/// reproduce the snapped point). Returns false if the point lies outside the mesh (or is
/// not finite). Scans every element (a bounding-box test each); for many points use a
/// PointLocator (point_locator.hpp).
bool embedPoint(const Mesh& mesh, const Vector& point, EmbeddedPoint& out, double tolerance = 1e-9);

/// Resolves a PointRefs value (list of node indices or {position: [..]}) to embedded points.
/// Throws ConfigError naming the entry for an out-of-range index or a position outside
/// (embedding tolerance 1e-9 * max(1 m, mesh bounding-box diagonal)). Uses a PointLocator
/// (point_locator.hpp), which is also the faster choice for embedding many points.
std::vector<EmbeddedPoint> resolvePointRefs(const Mesh& mesh, const Value& refs);

/// The (d*e) x (d*n) sparse matrix Phi with s = Phi q for embedded points.
SparseMatrix embeddingMatrix(const std::vector<EmbeddedPoint>& points, int dimension,
                             int node_count);

}  // namespace softafford
