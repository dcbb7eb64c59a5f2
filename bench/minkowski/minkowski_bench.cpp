// The minkowski metric scoring one combination: l = 2 (pair) and 3 (triple) contacts, K = 16,
// 32, 64 vertices, d = 2 and 3, on e = 2 markers with o = 3 feature components (the
// paper's distance + two line deviations), half-ball action sets (setup.md's candidates).
//   build/bin/minkowski_bench --benchmark_min_time=0.2
// Modes: support = Delta L_m by support functions only (area_metric: false; K unused);
// area = support + the area metric (eq. 29, CGAL Minkowski sums per marker);
// polygon = Delta L_m from the feature-space Minkowski sum + the area metric; mode 3: area
// with CGAL::minkowski_sum_2 instead of the edge merge (`minkowski_sum: cgal`).
// A ranking of 351 pairs costs 351 x the pair time plus the Jacobians (the core's part).
#include <benchmark/benchmark.h>

#include <random>

#include "minkowski_evaluation.hpp"

namespace {
using namespace softafford;
using namespace softafford::minkowski;

AffordanceQuery makeQuery(int d, int l) {
  std::mt19937 rng(42);
  std::normal_distribution<double> normal;
  auto random = [&](int rows, int cols) {
    Matrix m(rows, cols);
    for (Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
    return m;
  };
  const int e = 2, o = 3;
  AffordanceQuery q;
  q.dimension = d;
  for (int j = 0; j < l; ++j) {
    q.contact_nodes.push_back(j);
    q.marker_jacobians.push_back(0.1 * random(d * e, d));
    ActionSet set;
    set.radius = 2e-4;
    set.halfspace_normals = {random(d, 1)};
    q.action_sets.push_back(set);
  }
  q.dkappa_ds = random(o, d * e);
  q.kappa = random(o, 1);
  q.kappa_target = random(o, 1);
  q.weights = Vector::Ones(o);
  return q;
}

enum Mode { kSupport = 0, kArea = 1, kPolygon = 2, kAreaCgal = 3 };

void BM_Score(benchmark::State& state) {
  const int d = static_cast<int>(state.range(0)), l = static_cast<int>(state.range(1));
  const int K = static_cast<int>(state.range(2));
  const auto mode = static_cast<Mode>(state.range(3));
  const AffordanceQuery q = makeQuery(d, l);
  MinkowskiOptions options;
  options.vertices = K;
  options.area_metric = mode != kSupport;
  options.affordance = mode == kPolygon ? AffordanceSource::Polygon : AffordanceSource::Support;
  options.polygon_sum = mode == kAreaCgal ? PolygonSum::Cgal : PolygonSum::Merge;
  for (auto _ : state) benchmark::DoNotOptimize(evaluate(q, options).support);
  const char* labels[] = {"support", "support+area", "polygon+area", "support+area, cgal sums"};
  state.SetLabel(labels[mode]);
}

void arguments(benchmark::internal::Benchmark* b) {
  b->ArgNames({"d", "l", "K", "mode"});
  for (int d : {2, 3})
    for (int l : {2, 3}) {
      b->Args({d, l, 32, kSupport});
      for (int K : {16, 32, 64})
        for (int mode : {kArea, kPolygon}) b->Args({d, l, K, mode});
      if (d == 2) b->Args({d, l, 32, kAreaCgal});
    }
}

BENCHMARK(BM_Score)->Apply(arguments)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
