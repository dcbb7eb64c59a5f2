#include "grasp.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <stdexcept>

#include "point_text.hpp"

namespace softafford::sim_tissue {
namespace {

template <std::size_t N>
void countFacet(std::map<std::array<int, N>, int>& counts, std::array<int, N> facet) {
  std::sort(facet.begin(), facet.end());
  ++counts[facet];
}

template <std::size_t N>
NodeList nodesOfSingleFacets(const std::map<std::array<int, N>, int>& counts) {
  NodeList nodes;
  for (const auto& [facet, count] : counts)
    if (count == 1) nodes.insert(nodes.end(), facet.begin(), facet.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

}  // namespace

NodeList boundaryNodes(const Mesh& mesh) {
  const auto& el = mesh.elements;
  if (mesh.element_type == ElementType::Tetrahedron) {
    std::map<std::array<int, 3>, int> faces;
    for (Index e = 0; e < el.rows(); ++e) {
      const int a = el(e, 0), b = el(e, 1), c = el(e, 2), d = el(e, 3);
      countFacet<3>(faces, {a, b, c});
      countFacet<3>(faces, {a, b, d});
      countFacet<3>(faces, {a, c, d});
      countFacet<3>(faces, {b, c, d});
    }
    return nodesOfSingleFacets(faces);
  }
  std::map<std::array<int, 2>, int> edges;
  for (Index e = 0; e < el.rows(); ++e) {
    const int a = el(e, 0), b = el(e, 1), c = el(e, 2);
    countFacet<2>(edges, {a, b});
    countFacet<2>(edges, {b, c});
    countFacet<2>(edges, {c, a});
  }
  return nodesOfSingleFacets(edges);
}

std::vector<NodeList> selectGraspedNodes(const Mesh& mesh, const Vector& tool_rest_positions,
                                         const GraspOptions& options) {
  const int d = mesh.dimension;
  if (d <= 0 || tool_rest_positions.size() % d != 0)
    throw std::invalid_argument(
        "tool positions have " + std::to_string(tool_rest_positions.size()) +
        " coordinates, not a multiple of the dimension " + std::to_string(d));
  const int tools = static_cast<int>(tool_rest_positions.size() / d);
  NodeList candidates;
  if (options.boundary_only) {
    candidates = boundaryNodes(mesh);
  } else {
    candidates.resize(mesh.nodeCount());
    for (int i = 0; i < mesh.nodeCount(); ++i) candidates[i] = i;
  }
  NodeList fixed = options.fixed;
  std::sort(fixed.begin(), fixed.end());

  std::vector<NodeList> grasped(tools);
  std::vector<int> owner(mesh.nodeCount(), -1);
  const double reach = options.radius + 1e-9;
  for (int t = 0; t < tools; ++t) {
    const Vector tool = tool_rest_positions.segment(d * t, d);
    int skipped_fixed = 0;
    for (int node : candidates) {
      if ((mesh.node(node) - tool).norm() > reach) continue;
      if (std::binary_search(fixed.begin(), fixed.end(), node)) {
        ++skipped_fixed;
        continue;
      }
      if (owner[node] >= 0)
        throw std::invalid_argument("tools " + std::to_string(owner[node]) + " and " +
                                    std::to_string(t) + " both grasp world node " +
                                    std::to_string(node) + "; reduce grasp_radius");
      owner[node] = t;
      grasped[t].push_back(node);
    }
    if (grasped[t].empty()) {
      std::ostringstream msg;
      msg << "tool " << t << " at " << pointText(tool) << " grasps no "
          << (options.boundary_only ? "boundary " : "") << "node of the world mesh within "
          << options.radius << " m";
      if (skipped_fixed > 0) msg << " (" << skipped_fixed << " fixed nodes in reach)";
      msg << "; increase grasp_radius or move the contact";
      throw std::invalid_argument(msg.str());
    }
  }
  return grasped;
}

}  // namespace softafford::sim_tissue
