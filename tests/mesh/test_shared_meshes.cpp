// Optional: real SOFA meshes from an optional meshes folder beside the checkout, or from
// $SOFTAFFORD_SHARED_MESHES (each test reports "skipped", not "passed", when its mesh is absent).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "softafford/mesh_io.hpp"
#include "softafford/node_selection.hpp"
#include "softafford/point_locator.hpp"

namespace softafford {
namespace {

// The folder: $SOFTAFFORD_SHARED_MESHES if set, else the one CMake names.
std::string sharedMesh(const std::string& name) {
  const char* env = std::getenv("SOFTAFFORD_SHARED_MESHES");
  const std::filesystem::path folder =
      env != nullptr && *env != '\0' ? env : SOFTAFFORD_SHARED_MESHES;
  const std::filesystem::path path = folder / name;
  return std::filesystem::exists(path) ? path.string() : std::string();
}

/// Every tet centroid is located in a tet whose weights reproduce it.
void expectCentroidsEmbed(const Mesh& m) {
  const PointLocator locator(m);
  for (int e = 0; e < m.elementCount(); ++e) {
    Vector centroid = Vector::Zero(3);
    for (int a = 0; a < 4; ++a) centroid += 0.25 * m.node(m.elements(e, a));
    EmbeddedPoint p;
    ASSERT_TRUE(locator.locate(centroid, p)) << "tet " << e;
    Vector x = Vector::Zero(3);
    for (int a = 0; a < 4; ++a) x += p.weights[a] * m.node(p.nodes[a]);
    EXPECT_LE((x - centroid).norm(), 1e-12 * (1 + centroid.norm())) << "tet " << e;
  }
}

TEST(SharedMeshes, Liver) {
  const std::string path = sharedMesh("liver.msh");
  if (path.empty()) GTEST_SKIP() << "shared meshes folder not found";
  std::string notes;
  GmshOptions options;
  options.scale = 0.058;
  const Mesh m = readGmsh(path, options, &notes);
  EXPECT_EQ(m.nodeCount(), 181);
  EXPECT_EQ(m.elementCount(), 596);
  EXPECT_EQ(m.element_type, ElementType::Tetrahedron);
  const Eigen::Map<const Eigen::MatrixXd> x(m.rest.data(), 3, m.nodeCount());
  const Vector extent = x.rowwise().maxCoeff() - x.rowwise().minCoeff();
  EXPECT_NEAR(extent.maxCoeff(), 0.376, 0.01);  // the paper's liver length
  expectCentroidsEmbed(m);
}

TEST(SharedMeshes, Liver2WithNonContiguousIdsAndSurfaceElements) {
  const std::string path = sharedMesh("liver2.msh");
  if (path.empty()) GTEST_SKIP() << "shared meshes folder not found";
  std::string notes;
  const Mesh m = readGmsh(path, {}, &notes);
  EXPECT_EQ(m.nodeCount(), 507);
  EXPECT_EQ(m.elementCount(), 1493);
  EXPECT_NE(notes.find("860 triangles (type 2)"), std::string::npos) << notes;
  EXPECT_NE(notes.find("71 lines (type 1)"), std::string::npos) << notes;
  expectCentroidsEmbed(m);
}

TEST(SharedMeshes, Msh4Cube) {
  const std::string path = sharedMesh("msh4_cube.msh");
  if (path.empty()) GTEST_SKIP() << "shared meshes folder not found";
  const Mesh m = readGmsh(path);
  EXPECT_EQ(m.nodeCount(), 14);
  EXPECT_EQ(m.elementCount(), 24);
  double volume = 0;
  for (int e = 0; e < m.elementCount(); ++e) volume += m.elementMeasure(e);
  EXPECT_NEAR(volume, 1.0, 1e-12);
}

}  // namespace
}  // namespace softafford
