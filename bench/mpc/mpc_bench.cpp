// One MPC solve (mpc::MpcSolver, NLopt SLSQP) at the pre-tension's size: 2 contacts in 2D,
// 3 features (distance and two line deviations), 2 markers, 200 triangles' det F bounds, the
// two outward half-planes, horizon h = 1, 5, 10; with the provable pruning of strain rows
// (default) and without it (every element's two bounds at every step passed to SLSQP).
// The problem is linearised once on the PD model (pretension_scene.hpp, 10 static pushes).
//   build/bin/mpc_bench --benchmark_min_time=0.2
// Counters: evaluations (objective evaluations per solve), constraints passed, strain rows
// pruned, active constraints at the solution.
#include <benchmark/benchmark.h>

#include <map>

#include "mpc_solver.hpp"
#include "pretension_scene.hpp"

namespace {
using namespace softafford;
using namespace softafford::mpc;

testing::PretensionScene& scene(int horizon) {
  static std::map<int, testing::PretensionScene> cache;
  auto it = cache.find(horizon);
  if (it == cache.end()) it = cache.emplace(horizon, testing::makePretensionScene(horizon)).first;
  return it->second;
}

void solveBench(benchmark::State& state, bool prune, bool tight) {
  const int horizon = static_cast<int>(state.range(0));
  testing::PretensionScene& s = scene(horizon);
  MpcProblem problem = s.problem;
  if (tight) problem.strain->max = problem.strain->current.maxCoeff() + 1e-3;  // binds at once
  const FunctionFeatures features = testing::pretensionFeatures(s);
  MpcSettings settings;
  settings.prune_strain = prune;
  const MpcSolver solver(settings);
  MpcResult r;
  for (auto _ : state) {
    r = solver.solve(problem, features);
    benchmark::DoNotOptimize(r.first_action.data());
  }
  state.counters["evaluations"] = r.evaluations;
  state.counters["constraints"] = r.constraint_count;
  state.counters["pruned"] = r.strain_rows_pruned;
  state.counters["active"] = r.active_constraints;
  state.counters["status"] = r.status;
}

void pruned(benchmark::State& state) {
  solveBench(state, true, false);
}
void unpruned(benchmark::State& state) {
  solveBench(state, false, false);
}
// eps_max 1e-3 above the current maximum: strain rows bind within the first step.
void prunedBinding(benchmark::State& state) {
  solveBench(state, true, true);
}
void unprunedBinding(benchmark::State& state) {
  solveBench(state, false, true);
}

BENCHMARK(pruned)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(unpruned)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(prunedBinding)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(unprunedBinding)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
