// Gmsh import of well-formed files: versions 1, 2.2 and 4.1, options and notes.
#include <gtest/gtest.h>

#include "gmsh_samples.hpp"
#include "mesh_test_util.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford {
namespace {

using namespace mesh_test;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void expectTwoTets(const Mesh& m, double scale, const Vector3& shift) {
  ASSERT_EQ(m.dimension, 3);
  ASSERT_EQ(m.element_type, ElementType::Tetrahedron);
  ASSERT_EQ(m.nodeCount(), 5);  // node 99 is unused and dropped
  ASSERT_EQ(m.elementCount(), 2);
  // Renumbered in id order: 10, 20, 30, 40, 50 -> 0..4.
  const double expected[5][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(m.node(i)[k], expected[i][k] * scale + shift[k], 1e-15) << i << "," << k;
  EXPECT_EQ(m.elements(0, 0), 0);
  EXPECT_EQ(m.elements(0, 3), 3);
  EXPECT_EQ(m.elements(1, 0), 1);
  EXPECT_EQ(m.elements(1, 3), 4);
  const double s3 = scale * scale * scale;
  EXPECT_NEAR(m.elementMeasure(0), s3 / 6, 1e-14);
  EXPECT_NEAR(m.elementMeasure(1), s3 / 3, 1e-14);
}

TEST(Gmsh1, TwoTetsWithNonContiguousIds) {
  const std::string path = writeTemp("v1.msh", kMsh1TwoTets);
  std::string notes;
  const Mesh m = readGmsh(path, {}, &notes);
  expectTwoTets(m, 1.0, Vector3::Zero());
  EXPECT_EQ(m.source, path);
  EXPECT_TRUE(contains(notes, "Gmsh 1")) << notes;
  EXPECT_TRUE(contains(notes, "skipped 1 line (type 1)")) << notes;
  EXPECT_TRUE(contains(notes, "dropped 1 nodes")) << notes;
}

TEST(Gmsh1, ScaleThenTranslate) {
  const std::string path = writeTemp("v1.msh", kMsh1TwoTets);
  GmshOptions options;
  options.scale = 2.0;
  options.translate = Vector3(1, 2, 3);
  expectTwoTets(readGmsh(path, options), 2.0, Vector3(1, 2, 3));
}

TEST(Gmsh1, RejectsBadOptions) {
  const std::string path = writeTemp("v1.msh", kMsh1TwoTets);
  GmshOptions options;
  options.scale = 0;
  EXPECT_THROW(readGmsh(path, options), MeshError);
  options.scale = 1;
  options.translate = Vector2(1, 2);  // the mesh is 3D
  try {
    readGmsh(path, options);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_TRUE(contains(e.what(), "translate")) << e.what();
  }
}

TEST(Gmsh22, PlanarSquareSkipsPointsAndLines) {
  const std::string path = writeTemp("v22.msh", kMsh22Square);
  std::string notes;
  const Mesh m = readGmsh(path, {}, &notes);
  ASSERT_EQ(m.dimension, 2);
  ASSERT_EQ(m.element_type, ElementType::Triangle);
  ASSERT_EQ(m.nodeCount(), 4);
  ASSERT_EQ(m.elementCount(), 2);
  EXPECT_NEAR(m.elementMeasure(0) + m.elementMeasure(1), 1.0, 1e-15);
  EXPECT_EQ(m.node(2)[0], 1.0);  // id 8 = (1, 1)
  EXPECT_EQ(m.node(2)[1], 1.0);
  EXPECT_TRUE(contains(notes, "Gmsh 2.2")) << notes;
  EXPECT_TRUE(contains(notes, "1 line (type 1)")) << notes;
  EXPECT_TRUE(contains(notes, "1 point (type 15)")) << notes;
  EXPECT_TRUE(contains(notes, "planar")) << notes;
  EXPECT_NO_THROW(validateMesh(m, path));
}

TEST(Gmsh22, FlatTrianglesAsSurfaceAndTranslate2d) {
  const std::string path = writeTemp("v22.msh", kMsh22Square);
  GmshOptions options;
  options.planar_if_flat = false;
  const Mesh surface = readGmsh(path, options);
  EXPECT_EQ(surface.dimension, 3);
  EXPECT_TRUE(surface.isSurface());
  options.planar_if_flat = true;
  options.scale = 0.1;
  options.translate = Vector2(0.5, -0.5);
  const Mesh planar = readGmsh(path, options);
  ASSERT_EQ(planar.dimension, 2);
  EXPECT_NEAR(planar.node(2)[0], 0.6, 1e-15);
  EXPECT_NEAR(planar.node(2)[1], -0.4, 1e-15);
  EXPECT_NEAR(planar.elementMeasure(0) + planar.elementMeasure(1), 0.01, 1e-15);
}

TEST(Gmsh22, TriangleSurfaceInSpace) {
  std::string text = kMsh22Square;
  text.replace(text.find("8 1 1 0"), 7, "8 1 1 1");
  text.replace(text.find("12 0 1 0"), 8, "12 0 1 1");
  const Mesh m = readGmsh(writeTemp("tilted.msh", text));
  ASSERT_EQ(m.dimension, 3);
  EXPECT_TRUE(m.isSurface());
  EXPECT_NEAR(m.elementMeasure(0) + m.elementMeasure(1), std::sqrt(2.0), 1e-14);
}

TEST(Gmsh22, TetsWithBoundaryTrianglesAndCrlf) {
  const std::string text =
      "$MeshFormat\r\n2.2 0 8\r\n$EndMeshFormat\r\n$Nodes\r\n4\r\n1 0 0 0\r\n2 1 0 0\r\n"
      "3 0 1 0\r\n4 0 0 1\r\n$EndNodes\r\n$Elements\r\n3\r\n1 2 2 1 1 1 3 2\r\n"
      "2 2 0 1 2 4\r\n3 4 2 1 1 1 2 3 4\r\n$EndElements\r\n";
  std::string notes;
  const Mesh m = readGmsh(writeTemp("crlf.msh", text), {}, &notes);
  EXPECT_EQ(m.elementCount(), 1);
  EXPECT_NEAR(m.elementMeasure(0), 1.0 / 6, 1e-15);
  EXPECT_TRUE(contains(notes, "skipped 2 triangles (type 2)")) << notes;
}

TEST(Gmsh41, BlocksParametricNodesAndSkippedTypes) {
  const std::string path = writeTemp("v41.msh", kMsh41TwoTets);
  std::string notes;
  const Mesh m = readGmsh(path, {}, &notes);
  expectTwoTets(m, 1.0, Vector3::Zero());
  EXPECT_TRUE(contains(notes, "Gmsh 4.1")) << notes;
  EXPECT_TRUE(contains(notes, "1 triangle (type 2)")) << notes;
  EXPECT_TRUE(contains(notes, "1 point (type 15)")) << notes;
}

TEST(Gmsh41, ScaleAndTranslate) {
  GmshOptions options;
  options.scale = 0.5;
  options.translate = Vector3(-1, 0, 0.25);
  expectTwoTets(readGmsh(writeTemp("v41.msh", kMsh41TwoTets), options), 0.5, Vector3(-1, 0, 0.25));
}

TEST(Gmsh, ReorientOption) {
  std::string text = kMsh1TwoTets;
  text.replace(text.find("2 4 1 1 4 20 30 40 50"), 21, "2 4 1 1 4 30 20 40 50");
  const std::string path = writeTemp("inverted.msh", text);
  try {
    readGmsh(path);
    FAIL() << "expected MeshError";
  } catch (const MeshError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, path + ":13: element 2 (tetrahedron")) << what;
    EXPECT_TRUE(contains(what, "inverted")) << what;
    EXPECT_TRUE(contains(what, "reorient")) << what;
  }
  GmshOptions options;
  options.reorient = true;
  std::string notes;
  const Mesh m = readGmsh(path, options, &notes);
  EXPECT_TRUE(contains(notes, "reoriented 1")) << notes;
  EXPECT_NEAR(m.elementMeasure(1), 1.0 / 3, 1e-15);
  EXPECT_NO_THROW(validateMesh(m, path));
}

TEST(Gmsh, ReorientClockwisePlanarTriangle) {
  std::string text = kMsh22Square;
  text.replace(text.find("4 2 2 0 1 3 8 12"), 16, "4 2 2 0 1 3 12 8");
  const std::string path = writeTemp("cw.msh", text);
  EXPECT_THROW(readGmsh(path), MeshError);
  GmshOptions options;
  options.reorient = true;
  const Mesh m = readGmsh(path, options);
  EXPECT_NO_THROW(validateMesh(m, path));
}

}  // namespace
}  // namespace softafford

namespace softafford {
namespace {

std::string withLineEnds(std::string text, const std::string& ending) {
  std::string out;
  for (char c : text) out += c == '\n' ? ending : std::string(1, c);
  return out;
}

// Files from old Mac tools end lines with a lone CR; Windows ones with CRLF (issue 16: a
// CR-only file was "line has more than 1024 fields").
TEST(Gmsh, LineEndsLfCrlfAndCrReadTheSame) {
  for (const std::string* sample : {&kMsh1TwoTets, &kMsh22Square, &kMsh41TwoTets}) {
    const Mesh lf = readGmshText(*sample, "lf.msh");
    for (const std::string ending : {"\r\n", "\r"}) {
      const Mesh other = readGmshText(withLineEnds(*sample, ending), "other.msh");
      EXPECT_EQ(other.nodeCount(), lf.nodeCount());
      EXPECT_EQ(other.elements, lf.elements);
      EXPECT_EQ(other.rest, lf.rest);
    }
  }
  // Line numbers count CR-only line ends too: node 30 is on line 5.
  std::string broken = withLineEnds(kMsh1TwoTets, "\r");
  broken.replace(broken.find("30 0 1 0"), 8, "30 0 x 0");
  try {
    readGmshText(broken, "cr.msh");
    ADD_FAILURE() << "expected a MeshError";
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cr.msh:5: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace softafford
