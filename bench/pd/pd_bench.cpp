// PD model timings: step, Jacobian (l = 2 contacts, step and static modes), VJP and
// step + Jacobian, on 1 and 2 threads, for 2D squares and boxes of tets.
//   build/bin/pd_bench --benchmark_min_time=0.2
// Settings: the defaults (10 local/global iterations, tolerance 1e-6 m; Jacobian by PCG with
// relative residual 1e-8), E = 1e4 Pa, nu = 0.4, rho = 1000 kg/m^3, dt = 0.01 s.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <string>

#include "batched_eigen3.hpp"
#include "cholmod_factor.hpp"
#include "pd_model.hpp"
#include "softafford/mesh_io.hpp"

namespace {
using namespace softafford;
using namespace softafford::pd;

struct BenchCase {
  std::string name;
  Mesh mesh;
};

std::vector<BenchCase> cases() {
  return {
      {"2d_121", makeRectangle(0.1, 0.1, 0.01)},      {"2d_441", makeRectangle(0.1, 0.1, 0.005)},
      {"2d_1681", makeRectangle(0.1, 0.1, 0.0025)},   {"tet_1000", makeBox(0.09, 0.09, 0.09, 0.01)},
      {"tet_2197", makeBox(0.12, 0.12, 0.12, 0.01)},  {"tet_4913", makeBox(0.16, 0.16, 0.16, 0.01)},
      {"tet_19683", makeBox(0.26, 0.26, 0.26, 0.01)},
  };
}

struct Fixture {
  std::unique_ptr<PdModel> model;
  Vector q0, v0, action, g;
};

Fixture& fixture(const BenchCase& c, int threads) {
  static std::map<std::pair<std::string, int>, Fixture> cache;
  Fixture& f = cache[{c.name, threads}];
  if (f.model) return f;
  const Mesh& mesh = c.mesh;
  const int d = mesh.dimension, up = d - 1;  // y in 2D, z in 3D
  double top = 0.0;
  for (int i = 0; i < mesh.nodeCount(); ++i) top = std::max(top, mesh.rest(d * i + up));
  NodeList fixed, top_nodes;
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    if (mesh.rest(d * i + up) < 1e-9) fixed.push_back(i);
    if (mesh.rest(d * i + up) > top - 1e-9) top_nodes.push_back(i);
  }
  PdSettings s;
  s.threads = threads;
  // PD_BENCH_JACOBIAN_TOLERANCE overrides the Jacobian solver's relative residual (default 1e-8).
  if (const char* tol = std::getenv("PD_BENCH_JACOBIAN_TOLERANCE"))
    s.jacobian.tolerance = std::atof(tol);
  // PD_BENCH_PRECONDITIONER=hessian selects the lagged exact-Hessian preconditioner.
  if (const char* p = std::getenv("PD_BENCH_PRECONDITIONER"); p && std::string(p) == "hessian")
    s.jacobian.preconditioner = SensitivityPreconditioner::Hessian;
  f.model = std::make_unique<PdModel>(mesh, fixed, s);
  f.model->setContacts({top_nodes.front(), top_nodes.back()});
  f.action = Vector::Zero(2 * d);
  f.action(up) = 2e-4;  // 0.02 m/s * dt
  f.action(d + up) = 2e-4;
  f.action(0) = -1e-4;
  // a deformed starting state: 20 steps of the action
  for (int k = 0; k < 20; ++k) f.model->step(f.action);
  f.q0 = f.model->positions();
  f.v0 = f.model->velocities();
  f.g = Vector::Ones(f.q0.size());
  return f;
}

void stepBench(benchmark::State& state, const BenchCase& c, int threads) {
  Fixture& f = fixture(c, threads);
  int iterations = 0;
  for (auto _ : state) {
    f.model->setState(f.q0, f.v0);
    iterations = f.model->step(f.action).iterations;
  }
  state.counters["pd_iterations"] = iterations;
}

void jacobianBench(benchmark::State& state, const BenchCase& c, int threads, JacobianMode mode) {
  Fixture& f = fixture(c, threads);
  f.model->setState(f.q0, f.v0);
  f.model->step(f.action);
  Matrix J;
  SolveReport r;
  for (auto _ : state) {
    f.model->clearWarmStart();  // cold: from a zero initial guess
    r = f.model->jacobian(mode, J);
  }
  state.counters["krylov_iterations"] = r.iterations;
  state.counters["converged"] = r.converged;
}

void vjpBench(benchmark::State& state, const BenchCase& c, int threads) {
  Fixture& f = fixture(c, threads);
  f.model->setState(f.q0, f.v0);
  f.model->step(f.action);
  Vector out;
  SolveReport r;
  for (auto _ : state) r = f.model->vectorJacobianProduct(JacobianMode::Step, f.g, out);
  state.counters["krylov_iterations"] = r.iterations;
}

// One control cycle from a fixed state: step, then the step-mode Jacobian from a zero guess.
void stepJacobianBench(benchmark::State& state, const BenchCase& c, int threads) {
  Fixture& f = fixture(c, threads);
  Matrix J;
  for (auto _ : state) {
    f.model->setState(f.q0, f.v0);
    f.model->step(f.action);
    f.model->clearWarmStart();
    f.model->jacobian(JacobianMode::Step, J);
  }
}

// CPU time of the whole process (s): on a shared machine it is the better estimate of an idle
// core's wall time for one-thread runs (the BLAS and CHOLMOD run on the calling thread).
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Control cycles along a trajectory (the state moves on each step, as in MPC): step, then the
// Jacobian warm-started from the previous cycle's. Restarts from the fixture's state every
// 100 cycles. The counters split a cycle's wall time (ms): the step, the Hessian assembly at
// the new state, and the Jacobian solve given that assembly.
void trajectoryBench(benchmark::State& state, const BenchCase& c, int threads, SimdPath simd) {
  using Clock = std::chrono::steady_clock;
  Fixture& f = fixture(c, threads);
  const SimdPath default_simd = elementSimdPath();
  setElementSimdPath(simd);
  const int d = c.mesh.dimension, n = c.mesh.nodeCount();
  Matrix J;
  Eigen::MatrixXd X(n, d);
  f.model->setState(f.q0, f.v0);
  f.model->clearWarmStart();
  int cycle = 0;
  const int factorizations_before = f.model->hessianFactorizations(JacobianMode::Step);
  double krylov = 0.0, pd = 0.0, step_s = 0.0, assembly_s = 0.0, jacobian_s = 0.0;
  double step_cpu = 0.0, assembly_cpu = 0.0, jacobian_cpu = 0.0;
  for (auto _ : state) {
    if (++cycle % 100 == 0) f.model->setState(f.q0, f.v0);
    const auto t0 = Clock::now();
    const double c0 = processCpuSeconds();
    pd += f.model->step(f.action).iterations;
    const auto t1 = Clock::now();
    const double c1 = processCpuSeconds();
    const Vector& q = f.model->positions();
    for (int i = 0; i < n; ++i) X.row(i) = q.segment(d * i, d).transpose();
    f.model->system().assembleHessian(SystemMode::Step, X);  // jacobian() reuses it
    const auto t2 = Clock::now();
    const double c2 = processCpuSeconds();
    krylov += f.model->jacobian(JacobianMode::Step, J).iterations;
    const auto t3 = Clock::now();
    const double c3 = processCpuSeconds();
    step_s += std::chrono::duration<double>(t1 - t0).count();
    assembly_s += std::chrono::duration<double>(t2 - t1).count();
    jacobian_s += std::chrono::duration<double>(t3 - t2).count();
    step_cpu += c1 - c0;
    assembly_cpu += c2 - c1;
    jacobian_cpu += c3 - c2;
  }
  const double cycles = std::max(cycle, 1);
  state.counters["krylov_iterations"] = krylov / cycles;
  state.counters["pd_iterations"] = pd / cycles;
  state.counters["step_ms"] = 1e3 * step_s / cycles;
  state.counters["hessian_ms"] = 1e3 * assembly_s / cycles;
  state.counters["jacobian_ms"] = 1e3 * jacobian_s / cycles;
  state.counters["step_cpu_ms"] = 1e3 * step_cpu / cycles;
  state.counters["hessian_cpu_ms"] = 1e3 * assembly_cpu / cycles;
  state.counters["jacobian_cpu_ms"] = 1e3 * jacobian_cpu / cycles;
  // Hessian factorisations per cycle (`hessian` preconditioner; the step's Newton, if any,
  // shares the factor).
  state.counters["factorizations"] =
      (f.model->hessianFactorizations(JacobianMode::Step) - factorizations_before) / cycles;
  setElementSimdPath(default_simd);
}

// One solve with the exact Hessian's factor for the Jacobian's d * l right-hand sides, by
// CHOLMOD (path Off) or by triangular_solve.hpp on a SIMD path.
void hessianSolveBench(benchmark::State& state, const BenchCase& c, SimdPath path, bool single) {
  Fixture& f = fixture(c, 1);
  const int d = c.mesh.dimension, n = c.mesh.nodeCount();
  Eigen::MatrixXd X(n, d), Z;
  const Vector& q = f.q0;
  for (int i = 0; i < n; ++i) X.row(i) = q.segment(d * i, d).transpose();
  const PdHessian& h = f.model->system().assembleHessian(SystemMode::Step, X);
  CholmodFactor factor;
  factor.setSinglePrecisionSolves(single);
  if (!factor.factorizeSymmetric(h.H, false)) {
    state.SkipWithError(factor.error().c_str());
    return;
  }
  CholmodFactor::Workspace workspace;
  for (auto _ : state) factor.solve(h.B, Z, &workspace, path);
  state.counters["columns"] = static_cast<double>(h.B.cols());
  state.counters["factor_nonzeros"] = factor.factorNonzeros();
}

}  // namespace

int main(int argc, char** argv) {
  static const std::vector<BenchCase> all = cases();
  for (const BenchCase& c : all)
    for (int threads : {1, 2}) {
      const std::string suffix = c.name + "/threads:" + std::to_string(threads);
      benchmark::RegisterBenchmark(("step/" + suffix).c_str(), stepBench, c, threads)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("jacobian_step/" + suffix).c_str(), jacobianBench, c, threads,
                                   JacobianMode::Step)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("jacobian_static/" + suffix).c_str(), jacobianBench, c, threads,
                                   JacobianMode::Static)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("vjp/" + suffix).c_str(), vjpBench, c, threads)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("step_plus_jacobian/" + suffix).c_str(), stepJacobianBench, c,
                                   threads)
          ->Unit(benchmark::kMillisecond);
      // The element kernels' SIMD path: the best this CPU has, and (suffix /simd:NAME) each
      // other one, the scalar element-by-element kernels (simd:off) included, in the same run.
      // A cycle refactorises every ~10 cycles and the first one starts cold, so a mean needs
      // several tens of cycles: on the big meshes (>= 100 ms per cycle) that is more than the
      // usual --benchmark_min_time, which these benchmarks therefore override (6 s of CPU).
      const double trajectory_min_time = c.mesh.nodeCount() > 3000 ? 6.0 : 0.0;
      auto* best = benchmark::RegisterBenchmark(("trajectory_step_plus_jacobian/" + suffix).c_str(),
                                                trajectoryBench, c, threads, bestSimdPath());
      best->Unit(benchmark::kMillisecond);
      if (trajectory_min_time > 0.0) best->MinTime(trajectory_min_time);
      for (SimdPath simd : {SimdPath::Off, SimdPath::Generic, SimdPath::Avx2, SimdPath::Avx512})
        if (simd != bestSimdPath() && simdPathAvailable(simd)) {
          auto* other = benchmark::RegisterBenchmark(
              ("trajectory_step_plus_jacobian/" + suffix + "/simd:" + simdPathName(simd)).c_str(),
              trajectoryBench, c, threads, simd);
          other->Unit(benchmark::kMillisecond);
          if (trajectory_min_time > 0.0) other->MinTime(trajectory_min_time);
        }
    }
  for (const BenchCase& c : all)
    for (SimdPath simd : {SimdPath::Off, SimdPath::Generic, SimdPath::Avx2, SimdPath::Avx512})
      for (bool single : {false, true})
        if (simdPathAvailable(simd) && !(single && simd == SimdPath::Off))
          benchmark::RegisterBenchmark(("hessian_solve/" + c.name + "/simd:" + simdPathName(simd) +
                                        (single ? "/single" : ""))
                                           .c_str(),
                                       hessianSolveBench, c, simd, single)
              ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
