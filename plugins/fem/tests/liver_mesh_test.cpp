// The project's liver-like meshes (configs/meshes/liver.msh and the plant's liver_fine.msh,
// made by scripts/make-liver-mesh):
// readable by the SDK's Gmsh reader (which rejects inverted and degenerate tets), the
// paper's bounding box, and a quasi-static fem solve of the Fig. 6a set-up on it (base
// fixed, one surface node displaced by [0.025, 0, 0] m) with its Jacobian checked.
#include <gtest/gtest.h>

#include <cstdio>

#include "fem_model.hpp"
#include "fem_test_util.hpp"
#include "liver_scene.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/testing/jacobian_check.hpp"

namespace softafford::fem {
namespace {

TEST(LiverMesh, IsAValidTetMeshWithThePapersBoundingBox) {
  const Mesh mesh = testing::loadLiver();
  EXPECT_EQ(mesh.dimension, 3);
  EXPECT_EQ(mesh.element_type, ElementType::Tetrahedron);
  EXPECT_EQ(mesh.nodeCount(), 1309);
  EXPECT_EQ(mesh.elementCount(), 5760);
  Vector lo = Vector::Constant(3, 1e9), hi = Vector::Constant(3, -1e9);
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    lo = lo.cwiseMin(mesh.node(i));
    hi = hi.cwiseMax(mesh.node(i));
  }
  EXPECT_LT((hi - lo - Vector3(0.376, 0.245, 0.176)).cwiseAbs().maxCoeff(), 1e-6);
  double volume = 0.0, smallest = 1e9;
  for (int e = 0; e < mesh.elementCount(); ++e) {
    volume += mesh.elementMeasure(e);
    smallest = std::min(smallest, mesh.elementMeasure(e));
  }
  EXPECT_GT(smallest, 0.0);
  EXPECT_NEAR(volume, 0.00815, 0.0001);  // m^3, half of the bounding box
  EXPECT_GE(testing::liverBase(mesh).size(), 50u);
}

TEST(LiverMesh, ThePlantsFinerMeshHoldsEveryNodeOfTheModelMesh) {
  // configs/meshes/liver_fine.msh (--cells 16 10 12), the liver pipeline's plant: the same
  // shape with twice the layers in z, so the model's contact and marker nodes are plant nodes
  // (a surface node of the model could otherwise lie outside the plant's surface).
  const Mesh coarse = testing::loadLiver();
  const Mesh fine = readGmsh(std::string(SOFTAFFORD_SOURCE_DIR) + "/configs/meshes/liver_fine.msh");
  EXPECT_EQ(fine.nodeCount(), 2431);
  EXPECT_EQ(fine.elementCount(), 11520);
  double worst = 0.0;
  for (int i = 0; i < coarse.nodeCount(); ++i) {
    double nearest = 1e9;
    for (int j = 0; j < fine.nodeCount(); ++j)
      nearest = std::min(nearest, (fine.node(j) - coarse.node(i)).norm());
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-9);  // m; coordinates are written with 6 decimals by the same formula
  EXPECT_EQ(testing::liverBase(fine).size(), testing::liverBase(coarse).size());
}

TEST(LiverMesh, PushedSurfaceNodeSolvesAndItsStaticJacobianMatchesDifferences) {
  const Mesh mesh = testing::loadLiver();
  FemSettings s;
  s.elastic.law = MaterialLaw::NeoHookean;
  s.elastic.youngs_modulus = 3000.0;  // SOFA liver scene
  s.elastic.poisson_ratio = 0.3;
  s.elastic.density = 1000.0;
  s.fixed = testing::liverBase(mesh);
  s.newton.tolerance = 1e-12;  // the differences below need solves well below h * 1e-6
  FemModel model(mesh, s);
  const int tool = testing::liverToolNode(mesh);
  model.setContacts({tool});
  const SolveReport r = model.solveStatic(Vector3(0.025, 0.0, 0.0));
  ASSERT_TRUE(r.converged) << r.message;
  double largest_other = 0.0;
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (i != tool)
      largest_other =
          std::max(largest_other, (model.positions() - mesh.rest).segment<3>(3 * i).norm());
  std::printf(
      "liver: tool node %d, %d Newton iterations, largest displacement of another node "
      "%.4f m\n",
      tool, r.iterations, largest_other);
  EXPECT_GT(largest_other, 0.005);
  EXPECT_LT(largest_other, 0.025);
  model.reset();
  softafford::testing::JacobianCheckOptions o;
  o.absolute_step = 1e-5;  // m (edges ~2.5 cm)
  const auto check = softafford::testing::checkModelJacobian(model, Vector3(0.01, 0.0, 0.0),
                                                             JacobianMode::Static, o);
  std::printf("liver static Jacobian vs differences: %s\n", check.describe().c_str());
  EXPECT_LT(check.max_relative_error, 1e-6) << check.describe();
}

}  // namespace
}  // namespace softafford::fem
