// Which world-mesh nodes each simulated tool grasps.
#pragma once

#include <string>
#include <vector>

#include "softafford/mesh.hpp"
#include "softafford/types.hpp"

namespace softafford::sim_tissue {

/// Nodes on the boundary of the mesh, sorted: nodes of edges used by one triangle (2D and
/// surface meshes) or of faces used by one tetrahedron.
NodeList boundaryNodes(const Mesh& mesh);

struct GraspOptions {
  double radius = 0.0;        ///< m; nodes within this distance of the tool point are held
  bool boundary_only = true;  ///< hold only boundary nodes (a gripper pinches the edge)
  NodeList fixed;             ///< clamped nodes, never grasped (they are held already)
};

/// For each tool (rest positions, d*k, m), the world nodes it grasps: nodes within
/// options.radius (plus a 1e-9 m tolerance) of the tool point, boundary nodes only if asked,
/// fixed nodes skipped. Sorted per tool. Throws std::invalid_argument naming the tool when a
/// tool grasps no node or two tools grasp the same node.
std::vector<NodeList> selectGraspedNodes(const Mesh& mesh, const Vector& tool_rest_positions,
                                         const GraspOptions& options);

}  // namespace softafford::sim_tissue
