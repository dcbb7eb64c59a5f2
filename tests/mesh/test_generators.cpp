// Structured generators: the authors' 121-node mesh, surfaces, boxes; validateMesh.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "mesh_test_util.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford {
namespace {

using mesh_test::totalMeasure;

double signedArea2d(const Mesh& m, int e) {
  const Vector a = m.node(m.elements(e, 0)), b = m.node(m.elements(e, 1)),
               c = m.node(m.elements(e, 2));
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

double signedVolume(const Mesh& m, int e) {
  const Vector3 a = m.node(m.elements(e, 0));
  const Vector3 u = Vector3(m.node(m.elements(e, 1))) - a;
  const Vector3 v = Vector3(m.node(m.elements(e, 2))) - a;
  const Vector3 w = Vector3(m.node(m.elements(e, 3))) - a;
  return u.dot(v.cross(w)) / 6.0;
}

TEST(Rectangle, AuthorsMeshNumberingAndCoordinates) {
  const Mesh m = makeRectangle(0.1, 0.1, 0.01);
  ASSERT_EQ(m.dimension, 2);
  ASSERT_EQ(m.element_type, ElementType::Triangle);
  ASSERT_EQ(m.nodeCount(), 121);
  ASSERT_EQ(m.elementCount(), 200);
  // Nodes named in setup.md.
  const std::map<int, std::array<double, 2>> named = {
      {0, {0, 0}},        {10, {0.1, 0}},      {55, {0, 0.05}},    {98, {0.1, 0.08}},
      {93, {0.05, 0.08}}, {105, {0.06, 0.09}}, {83, {0.06, 0.07}}, {120, {0.1, 0.1}},
      {66, {0, 0.06}},    {115, {0.05, 0.1}}};
  for (const auto& [node, xy] : named) {
    EXPECT_NEAR(m.node(node)[0], xy[0], 1e-15) << "node " << node;
    EXPECT_NEAR(m.node(node)[1], xy[1], 1e-15) << "node " << node;
  }
  for (int row = 0; row <= 10; ++row)
    for (int col = 0; col <= 10; ++col) {
      EXPECT_NEAR(m.node(row * 11 + col)[0], col * 0.01, 1e-15);
      EXPECT_NEAR(m.node(row * 11 + col)[1], row * 0.01, 1e-15);
    }
  // Candidate contacts of setup.md lie on the left, right and top edges.
  for (int r = 1; r <= 9; ++r) {
    EXPECT_EQ(m.node(11 * r)[0], 0.0);
    EXPECT_NEAR(m.node(11 * r + 10)[0], 0.1, 1e-15);
  }
  for (int node = 111; node <= 119; ++node) EXPECT_NEAR(m.node(node)[1], 0.1, 1e-15);
  EXPECT_NO_THROW(validateMesh(m, "test"));
}

TEST(Rectangle, CounterClockwiseAreasAndConsistentDiagonal) {
  const Mesh m = makeRectangle(0.1, 0.1, 0.01);
  for (int e = 0; e < m.elementCount(); ++e) {
    EXPECT_NEAR(signedArea2d(m, e), 0.5e-4, 1e-18) << "element " << e;
    EXPECT_NEAR(m.elementMeasure(e), 0.5e-4, 1e-18);
    // Every triangle contains its cell's bottom-left to top-right diagonal.
    const auto row = m.elements.row(e);
    const int lowest = row.minCoeff();
    EXPECT_TRUE((row.array() == lowest + 12).any()) << "element " << e;
  }
  EXPECT_NEAR(totalMeasure(m), 0.01, 1e-15);
  // Conforming: 320 edges, the 40 on the boundary used once, the others twice.
  std::map<std::pair<int, int>, int> edges;
  for (int e = 0; e < m.elementCount(); ++e)
    for (int i = 0; i < 3; ++i) {
      const int a = m.elements(e, i), b = m.elements(e, (i + 1) % 3);
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  EXPECT_EQ(edges.size(), 320u);
  int boundary = 0;
  for (const auto& [edge, count] : edges) {
    EXPECT_LE(count, 2);
    if (count == 1) ++boundary;
  }
  EXPECT_EQ(boundary, 40);
}

TEST(Rectangle, NonSquareAndSource) {
  const Mesh m = makeRectangle(0.2, 0.1, 0.05);
  EXPECT_EQ(m.nodeCount(), 15);
  EXPECT_EQ(m.elementCount(), 16);
  EXPECT_NEAR(m.node(5)[1], 0.05, 1e-15);
  EXPECT_NEAR(m.node(14)[0], 0.2, 1e-15);
  EXPECT_NEAR(totalMeasure(m), 0.02, 1e-15);
  EXPECT_EQ(m.source, "rectangle 0.2x0.1 h=0.05");
}

TEST(Rectangle, RejectsSpacingThatDoesNotDivide) {
  try {
    makeRectangle(0.1, 0.1, 0.03);
    FAIL() << "expected MeshError";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("does not divide"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeRectangle(0.1, 0.1, 0.0), MeshError);
  EXPECT_THROW(makeRectangle(0.1, 0.1, -0.01), MeshError);
  EXPECT_THROW(makeRectangle(0.1, std::nan(""), 0.01), MeshError);
  EXPECT_THROW(makeRectangle(0.1, 0.1, 1.0), MeshError);   // zero cells
  EXPECT_THROW(makeRectangle(1.0, 1.0, 1e-6), MeshError);  // 1e12 nodes
  EXPECT_THROW(makeBox(0.1, 0.1, 0.1, 0.03), MeshError);
  // Within 1e-9 relative counts as dividing.
  EXPECT_EQ(makeRectangle(0.1, 0.1, 0.01 * (1 + 1e-11)).nodeCount(), 121);
}

TEST(RectangleSurface, SameNumberingInThreeDimensions) {
  const Mesh flat = makeRectangle(0.1, 0.1, 0.01);
  const Mesh m = makeRectangleSurface(0.1, 0.1, 0.01);
  ASSERT_EQ(m.dimension, 3);
  EXPECT_TRUE(m.isSurface());
  ASSERT_EQ(m.nodeCount(), 121);
  EXPECT_EQ(m.elements, flat.elements);
  for (int i = 0; i < 121; ++i) {
    EXPECT_EQ(m.node(i)[0], flat.node(i)[0]);
    EXPECT_EQ(m.node(i)[1], flat.node(i)[1]);
    EXPECT_EQ(m.node(i)[2], 0.0);
  }
  EXPECT_NEAR(totalMeasure(m), 0.01, 1e-15);
  EXPECT_NO_THROW(validateMesh(m, "test"));
}

TEST(Box, PositiveConformingTetsAndExactVolume) {
  const double lx = 0.1, ly = 0.2, lz = 0.3;
  const Mesh m = makeBox(lx, ly, lz, 0.1);
  ASSERT_EQ(m.dimension, 3);
  ASSERT_EQ(m.element_type, ElementType::Tetrahedron);
  ASSERT_EQ(m.nodeCount(), 2 * 3 * 4);
  ASSERT_EQ(m.elementCount(), 6 * 1 * 2 * 3);
  // node = (k * (ny + 1) + j) * (nx + 1) + i
  for (int k = 0; k <= 3; ++k)
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 1; ++i) {
        const Vector x = m.node((k * 3 + j) * 2 + i);
        EXPECT_NEAR(x[0], 0.1 * i, 1e-15);
        EXPECT_NEAR(x[1], 0.1 * j, 1e-15);
        EXPECT_NEAR(x[2], 0.1 * k, 1e-15);
      }
  for (int e = 0; e < m.elementCount(); ++e) {
    EXPECT_NEAR(signedVolume(m, e), 1e-3 / 6, 1e-18) << "tet " << e;
    EXPECT_NEAR(m.elementMeasure(e), 1e-3 / 6, 1e-18);
  }
  EXPECT_NEAR(totalMeasure(m), lx * ly * lz, 1e-16);
  // Conforming: every face is shared by two tets or lies on the box boundary.
  std::map<std::array<int, 3>, int> faces;
  for (int e = 0; e < m.elementCount(); ++e)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      int n = 0;
      for (int a = 0; a < 4; ++a)
        if (a != skip) f[n++] = m.elements(e, a);
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  int boundary = 0;
  const double extent[3] = {lx, ly, lz};
  for (const auto& [f, count] : faces) {
    ASSERT_LE(count, 2);
    if (count == 2) continue;
    ++boundary;
    bool on_boundary = false;
    for (int axis = 0; axis < 3; ++axis)
      for (double plane : {0.0, extent[axis]}) {
        bool all = true;
        for (int node : f) all = all && std::abs(m.node(node)[axis] - plane) < 1e-12;
        on_boundary = on_boundary || all;
      }
    EXPECT_TRUE(on_boundary) << "face " << f[0] << " " << f[1] << " " << f[2];
  }
  EXPECT_EQ(boundary, 2 * 2 * (1 * 2 + 1 * 3 + 2 * 3));
  EXPECT_NO_THROW(validateMesh(m, "test"));
}

TEST(Box, LargerBoxVolume) {
  const Mesh m = makeBox(0.1, 0.1, 0.1, 0.01);
  EXPECT_EQ(m.nodeCount(), 1331);
  EXPECT_EQ(m.elementCount(), 6000);
  EXPECT_NEAR(totalMeasure(m), 1e-3, 1e-15);
}

TEST(ValidateMesh, NamesTheBadElement) {
  const auto expectError = [](const Mesh& m, const std::string& part) {
    try {
      validateMesh(m, "my mesh");
      ADD_FAILURE() << "expected MeshError containing " << part;
    } catch (const MeshError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("my mesh"), std::string::npos) << what;
      EXPECT_NE(what.find(part), std::string::npos) << what;
    }
  };
  Mesh m = makeRectangle(0.02, 0.02, 0.01);
  std::swap(m.elements(3, 1), m.elements(3, 2));
  expectError(m, "element 3 (triangle");
  expectError(m, "inverted");
  m = makeRectangle(0.02, 0.02, 0.01);
  m.elements(2, 2) = 99;
  expectError(m, "element 2");
  m.elements(2, 2) = m.elements(2, 0);
  expectError(m, "repeated");
  m = makeRectangle(0.02, 0.02, 0.01);
  m.rest[2 * 4] = 0.005;  // node 4 onto the edge 0-1: triangle 0 (0, 1, 4) is collinear
  m.rest[2 * 4 + 1] = 0.0;
  expectError(m, "element 0 (triangle 0 1 4): degenerate");
  m = makeRectangle(0.02, 0.02, 0.01);
  m.rest[7] = std::numeric_limits<double>::infinity();
  expectError(m, "node 3");
  Mesh tets = makeBox(0.01, 0.01, 0.01, 0.01);
  std::swap(tets.elements(5, 0), tets.elements(5, 1));
  expectError(tets, "element 5 (tetrahedron");
  Mesh empty;
  expectError(empty, "no nodes");
}

TEST(ElementMeasure, OutOfRangeThrows) {
  const Mesh m = makeRectangle(0.02, 0.02, 0.01);
  EXPECT_THROW(m.elementMeasure(8), std::out_of_range);
  EXPECT_THROW(m.elementMeasure(-1), std::out_of_range);
}

}  // namespace
}  // namespace softafford
