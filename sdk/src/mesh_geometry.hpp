// Internal geometry helpers shared by the mesh sources (not part of the public SDK).
#pragma once

#include <Eigen/Core>
#include <string>

#include "softafford/mesh.hpp"

namespace softafford::detail {

/// Position of a node as a 3-vector (z = 0 for planar meshes).
Eigen::Vector3d nodePosition3(const Mesh& mesh, int node);

/// Signed measure of element `e`: signed area of a planar triangle (> 0 counter-clockwise),
/// unsigned area of a surface triangle, signed volume of a tet (> 0 positively oriented).
/// Indices must be in range.
double signedElementMeasure(const Mesh& mesh, int e);

/// Longest edge length of element `e` (m).
double longestEdge(const Mesh& mesh, int e);

/// Diagonal of the axis-aligned bounding box of all nodes (m); 0 for an empty mesh.
double boundingBoxDiagonal(const Mesh& mesh);

/// What is wrong with element `e`, or "" if nothing: an index out of range or repeated,
/// a non-finite coordinate, a degenerate shape (longest edge <= 1e-12 * `mesh_diagonal`, or
/// |measure| <= 1e-10 * longest_edge^k with k = 2 for triangles, 3 for tets) or, for planar
/// triangles and tets, negative orientation. `inverted` is set when the only problem is the
/// orientation (the element can be fixed by swapping two nodes).
std::string elementProblem(const Mesh& mesh, int e, double mesh_diagonal, bool* inverted = nullptr);

/// "tetrahedron" / "triangle".
const char* elementTypeName(ElementType type);

}  // namespace softafford::detail
