// Grasp selection on the authors' meshes: the 441-node plant under the 121-node model.
#include <gtest/gtest.h>

#include "grasp.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford::sim_tissue {
namespace {

const Mesh& worldMesh() {
  static const Mesh mesh = makeRectangle(0.1, 0.1, 0.005);
  return mesh;
}
const Mesh& modelMesh() {
  static const Mesh mesh = makeRectangle(0.1, 0.1, 0.01);
  return mesh;
}

Vector toolsAt(const NodeList& model_nodes) {
  Vector p(2 * model_nodes.size());
  for (std::size_t i = 0; i < model_nodes.size(); ++i)
    p.segment(2 * i, 2) = modelMesh().node(model_nodes[i]);
  return p;
}

// Model node (row r, col c) is world node (2r) * 21 + 2c (setup.md).
int worldNodeOf(int model_node) {
  return (2 * (model_node / 11)) * 21 + 2 * (model_node % 11);
}

TEST(Grasp, MeshesAreTheAuthors) {
  ASSERT_EQ(worldMesh().nodeCount(), 441);
  ASSERT_EQ(modelMesh().nodeCount(), 121);
  // The generator numbers both grids as setup.md says: every model node lies on the world
  // node worldNodeOf() names, so the world nodes below (210 under model node 55, 356 under
  // 98) are where the tools of the pre-tension task grasp.
  for (int node = 0; node < modelMesh().nodeCount(); ++node)
    EXPECT_LT((worldMesh().node(worldNodeOf(node)) - modelMesh().node(node)).norm(), 1e-12)
        << "model node " << node;
  EXPECT_LT((worldMesh().node(210) - Vector2(0.0, 0.05)).norm(), 1e-12);
  EXPECT_LT((worldMesh().node(356) - Vector2(0.1, 0.08)).norm(), 1e-12);
}

TEST(Grasp, BoundaryOfTheSheet) {
  const NodeList boundary = boundaryNodes(worldMesh());
  EXPECT_EQ(boundary.size(), 80u);  // 4 * 20 edge nodes
  EXPECT_TRUE(std::binary_search(boundary.begin(), boundary.end(), 210));
  EXPECT_FALSE(std::binary_search(boundary.begin(), boundary.end(), 211));
}

TEST(Grasp, ContactsOfThePretensionTaskHoldThreeEdgeNodes) {
  GraspOptions options;
  options.radius = 0.0051;
  options.fixed = {0, 1, 2};
  const auto grasped = selectGraspedNodes(worldMesh(), toolsAt({55, 98}), options);
  ASSERT_EQ(grasped.size(), 2u);
  // Left edge (x = 0, y = 0.05): the node under the contact and its neighbours along x = 0.
  EXPECT_EQ(grasped[0], (NodeList{189, 210, 231}));
  // Right edge (x = 0.1, y = 0.08).
  EXPECT_EQ(grasped[1], (NodeList{335, 356, 377}));
}

TEST(Grasp, WithoutTheBoundaryRuleTheInnerNeighbourIsHeldToo) {
  GraspOptions options;
  options.radius = 0.0051;
  options.boundary_only = false;
  const auto grasped = selectGraspedNodes(worldMesh(), toolsAt({55}), options);
  EXPECT_EQ(grasped[0], (NodeList{189, 210, 211, 231}));
}

TEST(Grasp, FixedNodesAreSkippedAndAnEmptyGraspIsAnError) {
  GraspOptions options;
  options.radius = 0.0051;
  for (int i = 0; i <= 20; ++i) options.fixed.push_back(i);  // bottom row
  // Model node 1 = (0.01, 0): on the clamped edge, everything in reach is fixed.
  EXPECT_THROW(selectGraspedNodes(worldMesh(), toolsAt({1}), options), std::invalid_argument);
  // Model node 12 = (0.01, 0.01) is inside the sheet: no boundary node within 5.1 mm.
  EXPECT_THROW(selectGraspedNodes(worldMesh(), toolsAt({12}), options), std::invalid_argument);
  // Model node 11 = (0, 0.01): world nodes 21, 42, 63 (none fixed).
  const auto grasped = selectGraspedNodes(worldMesh(), toolsAt({11}), options);
  EXPECT_EQ(grasped[0], (NodeList{21, 42, 63}));
}

TEST(Grasp, OverlappingToolsAreAnError) {
  GraspOptions options;
  options.radius = 0.0051;
  Vector tools(4);
  tools << 0.0, 0.05, 0.0, 0.055;
  EXPECT_THROW(selectGraspedNodes(worldMesh(), tools, options), std::invalid_argument);
}

}  // namespace
}  // namespace softafford::sim_tissue
