// Mesh measures and validation.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mesh_geometry.hpp"
#include "softafford/mesh.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford {
namespace detail {

Eigen::Vector3d nodePosition3(const Mesh& mesh, int node) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < mesh.dimension && k < 3; ++k) p[k] = mesh.rest[mesh.dimension * node + k];
  return p;
}

double signedElementMeasure(const Mesh& mesh, int e) {
  const auto row = mesh.elements.row(e);
  const Eigen::Vector3d a = nodePosition3(mesh, row[0]);
  const Eigen::Vector3d u = nodePosition3(mesh, row[1]) - a;
  const Eigen::Vector3d v = nodePosition3(mesh, row[2]) - a;
  if (mesh.element_type == ElementType::Tetrahedron) {
    const Eigen::Vector3d w = nodePosition3(mesh, row[3]) - a;
    return u.dot(v.cross(w)) / 6.0;
  }
  if (mesh.dimension == 2) return 0.5 * (u.x() * v.y() - u.y() * v.x());
  return 0.5 * u.cross(v).norm();
}

double longestEdge(const Mesh& mesh, int e) {
  const int k = mesh.nodesPerElement();
  double longest = 0.0;
  for (int i = 0; i < k; ++i)
    for (int j = i + 1; j < k; ++j)
      longest = std::max(longest, (nodePosition3(mesh, mesh.elements(e, i)) -
                                   nodePosition3(mesh, mesh.elements(e, j)))
                                      .norm());
  return longest;
}

double boundingBoxDiagonal(const Mesh& mesh) {
  const int n = mesh.nodeCount();
  if (n == 0) return 0.0;
  const Eigen::Map<const Eigen::MatrixXd> points(mesh.rest.data(), mesh.dimension, n);
  return (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).norm();
}

const char* elementTypeName(ElementType type) {
  return type == ElementType::Tetrahedron ? "tetrahedron" : "triangle";
}

std::string elementProblem(const Mesh& mesh, int e, double mesh_diagonal, bool* inverted) {
  if (inverted) *inverted = false;
  const int k = mesh.nodesPerElement();
  const int n = mesh.nodeCount();
  std::ostringstream out;
  for (int i = 0; i < k; ++i) {
    const int node = mesh.elements(e, i);
    if (node < 0 || node >= n) {
      out << "node index " << node << " out of range (mesh has " << n << " nodes)";
      return out.str();
    }
    for (int j = 0; j < i; ++j)
      if (mesh.elements(e, j) == node) {
        out << "node " << node << " repeated";
        return out.str();
      }
    for (int c = 0; c < mesh.dimension; ++c)
      if (!std::isfinite(mesh.rest[mesh.dimension * node + c])) {
        out << "node " << node << " has a non-finite coordinate";
        return out.str();
      }
  }
  const double longest = longestEdge(mesh, e);
  const double measure = signedElementMeasure(mesh, e);
  const int power = mesh.element_type == ElementType::Tetrahedron ? 3 : 2;
  const char* what = power == 3 ? "volume" : "area";
  if (!(longest > 1e-12 * mesh_diagonal) || std::abs(measure) <= 1e-10 * std::pow(longest, power)) {
    out << "degenerate (" << what << " " << measure << " m^" << power << ", longest edge "
        << longest << " m)";
    return out.str();
  }
  if (measure < 0) {
    if (inverted) *inverted = true;
    out << "inverted (signed " << what << " " << measure << " m^" << power
        << (power == 3 ? "; nodes must be positively oriented)"
                       : "; nodes must be counter-clockwise)");
    return out.str();
  }
  return {};
}

}  // namespace detail

double Mesh::elementMeasure(int e) const {
  if (e < 0 || e >= elementCount())
    throw std::out_of_range("Mesh::elementMeasure: element " + std::to_string(e) +
                            " out of range (mesh has " + std::to_string(elementCount()) +
                            " elements)");
  return std::abs(detail::signedElementMeasure(*this, e));
}

void validateMesh(const Mesh& mesh, const std::string& what) {
  const auto fail = [&](const std::string& message) { throw MeshError(what + ": " + message); };
  if (mesh.dimension != 2 && mesh.dimension != 3)
    fail("dimension must be 2 or 3, got " + std::to_string(mesh.dimension));
  if (mesh.dimension == 2 && mesh.element_type == ElementType::Tetrahedron)
    fail("tetrahedra need dimension 3");
  if (mesh.rest.size() % mesh.dimension != 0)
    fail("rest has " + std::to_string(mesh.rest.size()) + " entries, not a multiple of " +
         std::to_string(mesh.dimension));
  if (mesh.nodeCount() == 0) fail("no nodes");
  if (mesh.elementCount() == 0) fail("no elements");
  if (mesh.elements.cols() != mesh.nodesPerElement())
    fail("elements have " + std::to_string(mesh.elements.cols()) + " columns, expected " +
         std::to_string(mesh.nodesPerElement()));
  for (int i = 0; i < mesh.nodeCount(); ++i)
    for (int c = 0; c < mesh.dimension; ++c)
      if (!std::isfinite(mesh.rest[mesh.dimension * i + c]))
        fail("node " + std::to_string(i) + " has a non-finite coordinate");
  const double diagonal = detail::boundingBoxDiagonal(mesh);
  for (int e = 0; e < mesh.elementCount(); ++e) {
    const std::string problem = detail::elementProblem(mesh, e, diagonal);
    if (problem.empty()) continue;
    std::ostringstream nodes;
    for (int i = 0; i < mesh.nodesPerElement(); ++i) nodes << (i ? " " : "") << mesh.elements(e, i);
    fail("element " + std::to_string(e) + " (" + detail::elementTypeName(mesh.element_type) + " " +
         nodes.str() + "): " + problem);
  }
}

}  // namespace softafford
