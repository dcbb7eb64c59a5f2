// Markers: embedding points in a mesh (paper eq. 4) and the embedding matrix Phi.
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "mesh_geometry.hpp"
#include "softafford/node_selection.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/point_locator.hpp"

namespace softafford {

std::vector<EmbeddedPoint> resolvePointRefs(const Mesh& mesh, const Value& refs) {
  std::vector<Value> single;
  const std::vector<Value>* items = nullptr;
  if (refs.isList()) {
    items = &refs.asList();
  } else if (refs.isInt() || refs.isMap()) {
    single.push_back(refs);
    items = &single;
  } else {
    throw refs.error(
        "expected a list of points (each a node index or {position: [x, y(, z)]}), "
        "got " +
        refs.describe());
  }
  const int n = mesh.nodeCount();
  const int d = mesh.dimension;
  // Points on the boundary of the mesh count as inside up to rounding of the coordinates.
  const double tolerance = 1e-9 * std::max(1.0, detail::boundingBoxDiagonal(mesh));
  std::unique_ptr<PointLocator> locator;
  std::vector<EmbeddedPoint> out;
  for (const Value& item : *items) {
    if (item.isInt()) {
      const std::int64_t i = item.asInt();
      if (i < 0 || i >= n)
        throw item.error("node index " + std::to_string(i) + " out of range (the mesh has " +
                         std::to_string(n) + " nodes, 0.." + std::to_string(n - 1) + ")");
      out.push_back({{static_cast<int>(i)}, {1.0}});
      continue;
    }
    if (!item.isMap())
      throw item.error("expected a node index or {position: [x, y(, z)]}, got " + item.describe());
    for (const auto& [key, child] : item.asMap())
      if (key != "position") {
        const std::string suggestion = closestMatch(key, {"position"});
        throw item.errorAt(key, "unknown key '" + key + "' in a point" +
                                    (suggestion.empty() ? "" : " (did you mean 'position'?)"));
      }
    if (!item.has("position"))
      throw item.error("expected {position: [x, y(, z)]}: missing 'position'");
    const Value& position = item.at("position");
    const Vector p = position.asVector();
    if (p.size() != d)
      throw position.error("expected " + std::to_string(d) + " coordinates (the mesh is " +
                           std::to_string(d) + "D), got " + std::to_string(p.size()));
    if (!locator) locator = std::make_unique<PointLocator>(mesh);
    EmbeddedPoint embedded;
    if (!locator->locate(p, embedded, tolerance))
      throw position.error("position " + position.describe() +
                           (mesh.isSurface() ? " is not on the surface mesh (farther than "
                                             : " is outside the mesh (farther than ") +
                           std::to_string(tolerance) + " m from every element)");
    out.push_back(std::move(embedded));
  }
  return out;
}

SparseMatrix embeddingMatrix(const std::vector<EmbeddedPoint>& points, int dimension,
                             int node_count) {
  if (dimension < 1) throw std::invalid_argument("embeddingMatrix: dimension must be >= 1");
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < static_cast<int>(points.size()); ++j) {
    const EmbeddedPoint& point = points[j];
    if (point.nodes.size() != point.weights.size())
      throw std::invalid_argument("embeddingMatrix: point " + std::to_string(j) +
                                  " has different numbers of nodes and weights");
    for (std::size_t a = 0; a < point.nodes.size(); ++a) {
      const int node = point.nodes[a];
      if (node < 0 || node >= node_count)
        throw std::out_of_range("embeddingMatrix: point " + std::to_string(j) + " uses node " +
                                std::to_string(node) + " of a mesh with " +
                                std::to_string(node_count) + " nodes");
      for (int k = 0; k < dimension; ++k)
        entries.emplace_back(dimension * j + k, dimension * node + k, point.weights[a]);
    }
  }
  SparseMatrix phi(dimension * static_cast<Index>(points.size()),
                   dimension * static_cast<Index>(node_count));
  phi.setFromTriplets(entries.begin(), entries.end());
  return phi;
}

}  // namespace softafford
