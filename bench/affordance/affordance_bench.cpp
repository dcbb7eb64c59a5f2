// The affordance ranking (core/src/affordance_ranking.hpp), Jacobians included: every
// iteration ranks a freshly built pipeline (model at rest, no warm start), so the model's
// one contactJacobians() solve with all candidates held is timed with the scoring.
//   RankPairs27: the 325 pairs (of 351) of setup.md's 27 candidates 0.02 m apart, 121 nodes
//   RankPairs27All: all 351 pairs of them (min_distance 0: none filtered), the target
//   RankTriples60: the triples 0.02 m apart (of C(60, 3) = 34220) of the 60 free boundary
//     nodes of a 462-node sheet (triples_fine.yaml)
// Argument 0: superposition, 1: exact. The metric is `minkowski` by support functions
// (affordance: support) without its CGAL area metric (area_metric: false) -- the area
// metric's cost is the plugin's, see AreaMetric variants.
//   build/bin/affordance_bench --benchmark_filter=RankPairs27
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "pipeline.hpp"
#include "run_logger.hpp"

namespace softafford {
namespace {

/// `contacts` replaces the config's `auto` (nodes of the model that the world can grasp).
std::unique_ptr<core::Pipeline> build(const std::string& file, const std::string& contacts,
                                      bool exact, bool area_metric, bool filtered) {
  static core::RunLogger logger;
  static core::PluginRegistry registry({PLUGIN_DIR}, logger);
  const std::vector<std::string> overrides = {
      "affordance.jacobian=" + std::string(exact ? "exact" : "superposition"),
      "affordance.metric.area_metric=" + std::string(area_metric ? "true" : "false"),
      "contacts=" + contacts, "affordance.min_distance=" + std::string(filtered ? "0.02" : "0")};
  return core::buildPipeline(core::loadPipelineConfig(file, overrides, registry), registry);
}

void rank(benchmark::State& state, const std::string& file, const std::string& contacts,
          bool area_metric, bool filtered = true) {
  const bool exact = state.range(0) == 1;
  double jacobian_ms = 0, scoring_ms = 0;
  std::size_t scored = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto p = build(file, contacts, exact, area_metric, filtered);
    state.ResumeTiming();
    const core::AffordanceRanking r = core::rankCombinations(*p, *p->affordance_plan);
    benchmark::DoNotOptimize(r.ranked.data());
    jacobian_ms += r.jacobian_ms;
    scoring_ms += r.scoring_ms;
    scored = r.ranked.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["combinations"] = static_cast<double>(scored);
  state.counters["jacobian_ms"] = jacobian_ms / n;
  state.counters["scoring_ms"] = scoring_ms / n;
  state.SetLabel(exact ? "exact" : "superposition");
}

const std::string kPairs = std::string(PROJECT_CONFIG_DIR) + "/paper/affordance_83_93.yaml";
const std::string kTriples = std::string(BENCH_CONFIG_DIR) + "/triples_fine.yaml";

void RankPairs27(benchmark::State& state) {
  rank(state, kPairs, "[55, 98]", false);
}
void RankPairs27All(benchmark::State& state) {
  rank(state, kPairs, "[55, 98]", false, false);
}
void RankPairs27AreaMetric(benchmark::State& state) {
  rank(state, kPairs, "[55, 98]", true);
}
void RankTriples60(benchmark::State& state) {
  rank(state, kTriples, "[440, 461]", false);
}

BENCHMARK(RankPairs27)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(RankPairs27All)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(RankPairs27AreaMetric)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(RankTriples60)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace softafford
