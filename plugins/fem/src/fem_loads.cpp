#include "fem_loads.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <stdexcept>

namespace softafford::fem {

std::vector<BoundaryFacet> boundaryFacets(const Mesh& mesh, double thickness) {
  const int d = mesh.dimension;
  const bool tets = mesh.element_type == ElementType::Tetrahedron;
  const int per_facet = tets ? 3 : 2;
  static const int kTetFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  static const int kTriEdges[3][3] = {{0, 1, -1}, {1, 2, -1}, {2, 0, -1}};
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> count;
  for (int e = 0; e < mesh.elementCount(); ++e) {
    for (int f = 0; f < (tets ? 4 : 3); ++f) {
      std::array<int, 3> nodes{-1, -1, -1};
      for (int k = 0; k < per_facet; ++k)
        nodes[k] = mesh.elements(e, tets ? kTetFaces[f][k] : kTriEdges[f][k]);
      std::array<int, 3> key = nodes;
      std::sort(key.begin(), key.begin() + per_facet);
      auto& entry = count[key];
      ++entry.first;
      entry.second = nodes;
    }
  }
  std::vector<BoundaryFacet> facets;
  for (const auto& [key, entry] : count) {
    if (entry.first != 1) continue;
    BoundaryFacet facet;
    facet.nodes = entry.second;
    facet.node_count = per_facet;
    if (tets) {
      const Eigen::Vector3d a = mesh.rest.segment<3>(3 * facet.nodes[0]);
      const Eigen::Vector3d b = mesh.rest.segment<3>(3 * facet.nodes[1]);
      const Eigen::Vector3d c = mesh.rest.segment<3>(3 * facet.nodes[2]);
      facet.area = 0.5 * (b - a).cross(c - a).norm();
    } else {
      facet.area =
          (mesh.rest.segment(d * facet.nodes[1], d) - mesh.rest.segment(d * facet.nodes[0], d))
              .norm() *
          thickness;
    }
    facets.push_back(facet);
  }
  return facets;
}

Vector assembleLoads(const Mesh& mesh, double thickness, const std::vector<LoadSpec>& loads) {
  const int d = mesh.dimension;
  Vector f = Vector::Zero(d * mesh.nodeCount());
  std::vector<BoundaryFacet> facets;
  bool facets_built = false;
  for (size_t l = 0; l < loads.size(); ++l) {
    const LoadSpec& load = loads[l];
    const std::string name = "loads[" + std::to_string(l) + "]";
    if (load.value.size() != d)
      throw std::invalid_argument(name + ": the load vector needs " + std::to_string(d) +
                                  " components, got " + std::to_string(load.value.size()));
    if (load.nodes.empty()) throw std::invalid_argument(name + ": the node set is empty");
    for (int node : load.nodes)
      if (node < 0 || node >= mesh.nodeCount())
        throw std::invalid_argument(name + ": node " + std::to_string(node) + " out of range");
    if (load.kind == LoadSpec::Kind::NodalForce) {
      for (int node : load.nodes) f.segment(d * node, d) += load.value;
      continue;
    }
    if (!facets_built) {
      facets = boundaryFacets(mesh, thickness);
      facets_built = true;
    }
    std::vector<char> in_set(mesh.nodeCount(), 0);
    for (int node : load.nodes) in_set[node] = 1;
    std::vector<const BoundaryFacet*> selected;
    double area = 0.0;
    for (const BoundaryFacet& facet : facets) {
      bool all = true;
      for (int k = 0; k < facet.node_count; ++k) all = all && in_set[facet.nodes[k]];
      if (!all) continue;
      selected.push_back(&facet);
      area += facet.area;
    }
    if (selected.empty())
      throw std::invalid_argument(name + ": no boundary " + std::string(d == 2 ? "edge" : "face") +
                                  " has all its nodes in the node set");
    const Vector traction =
        load.kind == LoadSpec::Kind::Traction ? load.value : Vector(load.value / area);
    for (const BoundaryFacet* facet : selected)
      for (int k = 0; k < facet->node_count; ++k)
        f.segment(d * facet->nodes[k], d) += traction * facet->area / facet->node_count;
  }
  return f;
}

}  // namespace softafford::fem
