// Embedding points in a 21952-node (118098-tet) box: PointLocator build and query,
// embedPoint (a bounding-box scan), and a plain barycentric scan for comparison.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <random>

#include "softafford/mesh_io.hpp"
#include "softafford/node_selection.hpp"
#include "softafford/point_locator.hpp"

namespace {

using namespace softafford;

const Mesh& box() {
  static const Mesh mesh = makeBox(0.27, 0.27, 0.27, 0.01);
  return mesh;
}

std::vector<Vector> randomPoints(int count) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(0.0, 0.27);
  std::vector<Vector> points;
  for (int i = 0; i < count; ++i)
    points.push_back(Vector3(coordinate(random), coordinate(random), coordinate(random)));
  return points;
}

void BM_BuildLocator(benchmark::State& state) {
  box();  // built outside the timed loop
  for (auto _ : state) benchmark::DoNotOptimize(PointLocator(box()));
}
BENCHMARK(BM_BuildLocator)->Unit(benchmark::kMillisecond);

void BM_Locate(benchmark::State& state) {
  const PointLocator locator(box());
  const auto points = randomPoints(1024);
  std::size_t i = 0;
  EmbeddedPoint out;
  for (auto _ : state) benchmark::DoNotOptimize(locator.locate(points[i++ % points.size()], out));
}
BENCHMARK(BM_Locate)->Unit(benchmark::kMicrosecond);

void BM_EmbedPoint(benchmark::State& state) {
  const auto points = randomPoints(64);
  std::size_t i = 0;
  EmbeddedPoint out;
  for (auto _ : state)
    benchmark::DoNotOptimize(embedPoint(box(), points[i++ % points.size()], out));
}
BENCHMARK(BM_EmbedPoint)->Unit(benchmark::kMillisecond);

/// Every tet's barycentric coordinates until one contains the point.
void BM_BruteForce(benchmark::State& state) {
  const Mesh& m = box();
  const auto points = randomPoints(64);
  std::size_t i = 0;
  for (auto _ : state) {
    const Vector3 p = points[i++ % points.size()];
    int found = -1;
    for (int e = 0; e < m.elementCount() && found < 0; ++e) {
      const Vector3 a = m.node(m.elements(e, 0));
      Eigen::Matrix3d edges;
      for (int k = 0; k < 3; ++k) edges.col(k) = Vector3(m.node(m.elements(e, k + 1))) - a;
      const Vector3 local = edges.inverse() * (p - a);
      if ((local.array() >= 0).all() && local.sum() <= 1) found = e;
    }
    benchmark::DoNotOptimize(found);
  }
}
BENCHMARK(BM_BruteForce)->Unit(benchmark::kMillisecond);

}  // namespace
