// The Fig. 6a scene on the project's liver mesh: base nodes fixed, one tool node.
#pragma once

#include <string>

#include "softafford/mesh.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford::fem::testing {

inline Mesh loadLiver() {
  return readGmsh(std::string(SOFTAFFORD_SOURCE_DIR) + "/configs/meshes/liver.msh");
}

/// Nodes of the flat inferior surface (z <= 5 mm): the fixed base.
inline NodeList liverBase(const Mesh& mesh) {
  NodeList nodes;
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (mesh.rest(3 * i + 2) <= 0.005) nodes.push_back(i);
  return nodes;
}

/// The node nearest to (0.30, 0.20, 0.14) m, on the superior-anterior surface of the right
/// lobe: the tool node pushed by [0.025, 0, 0] m.
inline int liverToolNode(const Mesh& mesh) {
  int best = 0;
  double best_distance = 1e9;
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    const double distance = (mesh.node(i) - Vector3(0.30, 0.20, 0.14)).norm();
    if (distance < best_distance) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace softafford::fem::testing
