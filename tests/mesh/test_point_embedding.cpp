// Markers: embedPoint / PointLocator (paper eq. 4), resolvePointRefs, embeddingMatrix.
#include <gtest/gtest.h>

#include <random>

#include "softafford/mesh_io.hpp"
#include "softafford/node_selection.hpp"
#include "softafford/point_locator.hpp"
#include "value_builders.hpp"

namespace softafford {
namespace {

using namespace mesh_test;

/// sum_k w_k x_{n_k}
Vector reproduce(const Mesh& mesh, const EmbeddedPoint& p) {
  Vector x = Vector::Zero(mesh.dimension);
  for (std::size_t k = 0; k < p.nodes.size(); ++k) x += p.weights[k] * mesh.node(p.nodes[k]);
  return x;
}

void expectValidWeights(const Mesh& mesh, const EmbeddedPoint& p) {
  ASSERT_EQ(p.nodes.size(), static_cast<std::size_t>(mesh.nodesPerElement()));
  ASSERT_EQ(p.weights.size(), p.nodes.size());
  double sum = 0;
  for (double w : p.weights) {
    EXPECT_GE(w, 0.0);
    sum += w;
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
}

void expectEmbedsRandomPoints(const Mesh& mesh, const Vector& lo, const Vector& hi, int count) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const PointLocator locator(mesh);
  for (int i = 0; i < count; ++i) {
    Vector x(mesh.dimension);
    for (int k = 0; k < mesh.dimension; ++k) x[k] = lo[k] + (hi[k] - lo[k]) * unit(random);
    EmbeddedPoint p;
    ASSERT_TRUE(locator.locate(x, p)) << x.transpose();
    expectValidWeights(mesh, p);
    EXPECT_LE((reproduce(mesh, p) - x).norm(), 1e-12) << x.transpose();
  }
}

TEST(EmbedPoint, PlanarTrianglesReproduceThePoint) {
  const Mesh m = makeRectangle(0.1, 0.1, 0.01);
  expectEmbedsRandomPoints(m, Vector2(0, 0), Vector2(0.1, 0.1), 500);
  EmbeddedPoint p;
  ASSERT_TRUE(embedPoint(m, Vector2(0.055, 0.085), p));
  expectValidWeights(m, p);
  EXPECT_LE((reproduce(m, p) - Vector2(0.055, 0.085)).norm(), 1e-12);
  // At a node: all the weight on that node.
  ASSERT_TRUE(embedPoint(m, m.node(93), p));
  for (std::size_t k = 0; k < p.nodes.size(); ++k)
    EXPECT_NEAR(p.weights[k], p.nodes[k] == 93 ? 1.0 : 0.0, 1e-12);
  // Corners and edges of the domain are inside.
  for (const Vector2& x :
       {Vector2(0, 0), Vector2(0.1, 0.1), Vector2(0.1, 0.037), Vector2(0.04, 0)}) {
    ASSERT_TRUE(embedPoint(m, x, p)) << x.transpose();
    EXPECT_LE((reproduce(m, p) - x).norm(), 1e-12);
  }
}

TEST(EmbedPoint, OutsideAndWithinTolerance) {
  const Mesh m = makeRectangle(0.1, 0.1, 0.01);
  EmbeddedPoint p;
  EXPECT_FALSE(embedPoint(m, Vector2(0.2, 0.05), p));
  EXPECT_FALSE(embedPoint(m, Vector2(-1e-6, 0.05), p));
  EXPECT_FALSE(embedPoint(m, Vector2(0.05, 0.1 + 1e-8), p));
  // Within the tolerance: snapped onto the boundary.
  ASSERT_TRUE(embedPoint(m, Vector2(0.05, 0.1 + 1e-10), p));
  EXPECT_LE((reproduce(m, p) - Vector2(0.05, 0.1)).norm(), 1e-15);
  ASSERT_TRUE(embedPoint(m, Vector2(0.1 + 3e-4, -4e-4), p, 1e-3));
  EXPECT_LE((reproduce(m, p) - Vector2(0.1, 0)).norm(), 1e-15);
  EXPECT_THROW(embedPoint(m, Vector3(0.05, 0.05, 0), p), std::invalid_argument);
  EXPECT_FALSE(embedPoint(m, Vector2(std::nan(""), 0.05), p));
}

TEST(EmbedPoint, TetrahedraReproduceThePoint) {
  const Mesh m = makeBox(0.1, 0.05, 0.08, 0.01);
  expectEmbedsRandomPoints(m, Vector3(0, 0, 0), Vector3(0.1, 0.05, 0.08), 500);
  EmbeddedPoint p;
  EXPECT_FALSE(embedPoint(m, Vector3(0.05, 0.06, 0.04), p));
  ASSERT_TRUE(embedPoint(m, Vector3(0.1, 0.05, 0.08), p));
  EXPECT_LE((reproduce(m, p) - Vector3(0.1, 0.05, 0.08)).norm(), 1e-15);
  // Just outside a face, within a given tolerance: projected onto the face.
  ASSERT_TRUE(embedPoint(m, Vector3(0.033, 0.021, 0.08 + 5e-4), p, 1e-3));
  EXPECT_LE((reproduce(m, p) - Vector3(0.033, 0.021, 0.08)).norm(), 1e-14);
  EXPECT_FALSE(embedPoint(m, Vector3(0.033, 0.021, 0.08 + 5e-4), p, 1e-4));
}

TEST(EmbedPoint, SurfaceProjectsOntoTheNearestTriangle) {
  const Mesh m = makeRectangleSurface(0.1, 0.1, 0.01);
  EmbeddedPoint p;
  ASSERT_TRUE(embedPoint(m, Vector3(0.03, 0.045, 0), p));
  expectValidWeights(m, p);
  EXPECT_LE((reproduce(m, p) - Vector3(0.03, 0.045, 0)).norm(), 1e-12);
  EXPECT_FALSE(embedPoint(m, Vector3(0.03, 0.045, 1e-3), p));
  ASSERT_TRUE(embedPoint(m, Vector3(0.03, 0.045, 1e-3), p, 2e-3));
  EXPECT_LE((reproduce(m, p) - Vector3(0.03, 0.045, 0)).norm(), 1e-12);
  EXPECT_FALSE(embedPoint(m, Vector3(0.2, 0.045, 0), p, 2e-3));
}

TEST(EmbedPoint, LargeTetMeshAgreesWithGeometry) {
  // 28^3 = 21952 nodes, 118098 tets.
  const Mesh m = makeBox(0.27, 0.27, 0.27, 0.01);
  ASSERT_GT(m.nodeCount(), 20000);
  expectEmbedsRandomPoints(m, Vector3(0, 0, 0), Vector3(0.27, 0.27, 0.27), 2000);
}

TEST(EmbedPoint, ScanAndLocatorAgree) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-0.02, 0.12);
  for (const Mesh& m : {makeRectangle(0.1, 0.1, 0.01), makeBox(0.1, 0.1, 0.1, 0.02),
                        makeRectangleSurface(0.1, 0.1, 0.01)}) {
    const PointLocator locator(m);
    int inside = 0;
    for (int i = 0; i < 400; ++i) {
      Vector x(m.dimension);
      for (int k = 0; k < m.dimension; ++k) x[k] = coordinate(random);
      if (m.isSurface()) x[2] *= 0.05;
      const double tolerance = i % 2 ? 1e-9 : 3e-3;
      EmbeddedPoint a, b;
      const bool found = embedPoint(m, x, a, tolerance);
      ASSERT_EQ(found, locator.locate(x, b, tolerance)) << x.transpose();
      if (!found) continue;
      ++inside;
      EXPECT_LE((reproduce(m, a) - reproduce(m, b)).norm(), 1e-12) << x.transpose();
      EXPECT_LE((reproduce(m, a) - x).norm(), tolerance * (1 + 1e-9)) << x.transpose();
    }
    EXPECT_GT(inside, 50);
  }
}

TEST(PointRefs, NodeIndicesAndPositions) {
  const Mesh m = makeRectangle(0.1, 0.1, 0.01);
  const Value refs = rooted(
      Value::list({Value::integer(93, at(1)), entry("position", reals({0.055, 0.085}, 2))}, at(1)),
      "features.markers");
  const auto points = resolvePointRefs(m, refs);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].nodes, std::vector<int>{93});
  EXPECT_EQ(points[0].weights, std::vector<double>{1.0});
  expectValidWeights(m, points[1]);
  EXPECT_LE((reproduce(m, points[1]) - Vector2(0.055, 0.085)).norm(), 1e-12);
}

void expectPointRefsError(const Mesh& m, const Value& refs, const std::vector<std::string>& parts) {
  try {
    resolvePointRefs(m, rooted(refs, "features.markers"));
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const auto& part : parts)
      EXPECT_NE(what.find(part), std::string::npos) << "missing '" << part << "' in: " << what;
  }
}

TEST(PointRefs, ErrorsNameTheEntry) {
  const Mesh m = makeRectangle(0.1, 0.1, 0.01);
  expectPointRefsError(m,
                       Value::list({Value::integer(3, at(1)), Value::integer(200, at(2))}, at(1)),
                       {"test.yaml:2:3", "features.markers[1]", "node index 200 out of range"});
  expectPointRefsError(m, Value::list({entry("position", reals({0.15, 0.05}, 3))}, at(3)),
                       {"test.yaml:3", "features.markers[0].position", "outside the mesh"});
  expectPointRefsError(m, Value::list({entry("position", reals({0.05, 0.05, 0}, 3))}, at(3)),
                       {"expected 2 coordinates"});
  expectPointRefsError(m, Value::list({entry("positon", reals({0.05, 0.05}, 3))}, at(3)),
                       {"unknown key 'positon'", "did you mean 'position'"});
  expectPointRefsError(m, Value::list({Value::string("tip", at(4))}, at(4)),
                       {"test.yaml:4", "expected a node index or {position"});
  const Mesh surface = makeRectangleSurface(0.1, 0.1, 0.01);
  expectPointRefsError(surface,
                       Value::list({entry("position", reals({0.05, 0.05, 0.01}, 3))}, at(3)),
                       {"not on the surface mesh"});
}

TEST(EmbeddingMatrix, MapsNodePositionsToMarkers) {
  const Mesh m = makeBox(0.02, 0.02, 0.02, 0.01);
  std::vector<EmbeddedPoint> points(3);
  ASSERT_TRUE(embedPoint(m, Vector3(0.013, 0.004, 0.017), points[0]));
  points[1] = {{5}, {1.0}};
  ASSERT_TRUE(embedPoint(m, Vector3(0.001, 0.019, 0.01), points[2]));
  const SparseMatrix phi = embeddingMatrix(points, 3, m.nodeCount());
  ASSERT_EQ(phi.rows(), 9);
  ASSERT_EQ(phi.cols(), 3 * m.nodeCount());
  const Vector s = phi * m.rest;
  EXPECT_LE((s.segment<3>(0) - Vector3(0.013, 0.004, 0.017)).norm(), 1e-12);
  EXPECT_LE((s.segment<3>(3) - m.node(5)).norm(), 0.0);
  EXPECT_LE((s.segment<3>(6) - Vector3(0.001, 0.019, 0.01)).norm(), 1e-12);
  // Each row sums to 1 (a translation of every node moves each marker by the same amount).
  const Vector ones = Vector::Ones(phi.cols());
  EXPECT_LE(((phi * ones).array() - 1.0).abs().maxCoeff(), 1e-14);
  // The entries themselves.
  EXPECT_EQ(phi.coeff(3 + 1, 3 * 5 + 1), 1.0);
  EXPECT_EQ(phi.coeff(3 + 1, 3 * 5), 0.0);
  EXPECT_THROW(embeddingMatrix({{{999}, {1.0}}}, 3, m.nodeCount()), std::out_of_range);
}

}  // namespace
}  // namespace softafford
