// The MPC on the two shipped scenes, through the plugin's controller class (MpcController):
// - solve: one MPC solve (MpcSolver) for h = 1, 3, 5 with EVERY element's strain bounds
//   (det F in [0, 1.4]; provable pruning on, as the plugin runs), linearised at the state;
// - tick: the whole control tick of a run, model step with the last action + the model's
//   static Jacobian and strain gradient + MPC h = 3 + the features at the predicted markers
//   (MpcController::computeAction does the last three), along a moving state; the counters
//   split the CPU time of a tick (thread clock, ms): step, features at the measured markers,
//   and computeAction's stages (MpcStageTimes: Jacobian with M = Phi J, strain eps and G,
//   S = G J, the solve).
// Scenes: `pretension` (experiment 1: the 121-node PD sheet, contacts 55 and 98, markers 93
// and 105, distance x1.10 with the line deviations, a_max 2e-4 m, pre-stretched by 10 static
// pushes) and `liver` (experiment 5: configs/meshes/liver.msh, 1309 nodes, 5760 tets, base
// fixed, contact 1290, marker 1306 to a 7.3 cm offset, a_max 1e-3 m, Hessian-preconditioned
// Jacobian as liver_retraction_mpc.yaml).
//   build/bin/mpc_tick_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "mpc_controller.hpp"
#include "pd_model.hpp"
#include "pretension_scene.hpp"
#include "softafford/feature_function.hpp"
#include "softafford/mesh_io.hpp"
#include "test_features.hpp"
#include "thread_cpu_clock.hpp"

#ifndef SOFTAFFORD_CONFIG_DIR
#error "SOFTAFFORD_CONFIG_DIR must name the repository's configs/ folder"
#endif

namespace {
using namespace softafford;
using namespace softafford::mpc;

struct Scene {
  std::unique_ptr<pd::PdModel> model;
  std::unique_ptr<FunctionFeatures> features;
  Vector kappa_target, weights;
  double a_max = 0.0;
  int d = 2, l = 0;

  ControlInput input() const {
    ControlInput in;
    in.dimension = d;
    in.contact_count = l;
    in.markers = model->markerPositions();
    in.marker_valid.assign(model->markerCount(), true);
    in.kappa = features->value(in.markers);
    in.dkappa_ds = features->jacobian(in.markers);
    in.kappa_target = kappa_target;
    in.weights = weights;
    in.limits.max_action_norm = a_max;
    in.limits.strain = StrainLimit{StrainMeasure::AreaRatio, 0.0, 1.4};
    in.model = model.get();
    in.features = features.get();
    return in;
  }
};

Scene pretension(bool hessian_jacobian) {
  testing::PretensionScene p = testing::makePretensionScene(3, 10, hessian_jacobian);
  Scene s;
  s.model = std::move(p.model);
  s.features = std::make_unique<FunctionFeatures>(testing::pretensionFeatures(p));
  s.kappa_target = p.problem.kappa_target;
  s.weights = p.problem.weights;
  s.a_max = 2e-4;
  s.l = 2;
  return s;
}

Scene liver() {
  Scene s;
  const Mesh mesh = readGmsh(std::string(SOFTAFFORD_CONFIG_DIR) + "/meshes/liver.msh");
  NodeList fixed;
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (mesh.rest(3 * i + 2) <= 0.005) fixed.push_back(i);
  pd::PdSettings settings;
  settings.material.youngs_modulus = 3000.0;
  settings.material.poisson_ratio = 0.3;
  settings.jacobian.preconditioner = pd::SensitivityPreconditioner::Hessian;
  s.model = std::make_unique<pd::PdModel>(mesh, fixed, settings);
  s.model->setContacts({1290});
  s.model->setMarkers({EmbeddedPoint{{1306}, {1.0}}});
  const Vector s0 = s.model->markerPositions();
  s.features = std::make_unique<FunctionFeatures>(
      testing::linearFeatures(Matrix::Identity(3, 3), Vector::Zero(3)));
  s.kappa_target = s0 + (Vector(3) << -0.04, 0.06, 0.01).finished();
  s.weights = Vector::Ones(3);
  s.a_max = 1e-3;
  s.d = 3;
  s.l = 1;
  return s;
}

enum class Which { Pretension, PretensionHessian, Liver };

Scene& scene(Which which) {
  // Built on first use, so that a filtered run builds only its scene.
  switch (which) {
    case Which::Liver: {
      static Scene l = liver();
      return l;
    }
    case Which::PretensionHessian: {
      static Scene ph = pretension(true);
      return ph;
    }
    default: {
      static Scene p = pretension(false);
      return p;
    }
  }
}

MpcControllerOptions options(int horizon) {
  MpcControllerOptions o;
  o.horizon = horizon;
  o.discount = 0.9;
  return o;
}

void solveBench(benchmark::State& state, Which which) {
  Scene& s = scene(which);
  MpcController controller(options(static_cast<int>(state.range(0))));
  controller.reset(s.d, s.l, s.model->markerCount());
  const ControlInput in = s.input();
  for (auto _ : state) {
    controller.reset(s.d, s.l, s.model->markerCount());  // no warm start between solves
    benchmark::DoNotOptimize(controller.computeAction(in).data());
  }
  // Only the solver's own time (the Jacobian and strain gradient are in `tick`).
  const MpcResult& r = controller.lastResult();
  state.counters["solve_ms"] = 1e3 * r.solve_time_s;
  state.counters["evaluations"] = r.evaluations;
  state.counters["constraints"] = r.constraint_count;
  state.counters["pruned"] = r.strain_rows_pruned;
  state.counters["active"] = r.active_constraints;
}

void tickBench(benchmark::State& state, Which which) {
  Scene& s = scene(which);
  const Vector q0 = s.model->positions(), v0 = s.model->velocities();
  MpcController controller(options(3));
  controller.reset(s.d, s.l, s.model->markerCount());
  controller.recordStageTimes(true);
  Vector action = Vector::Zero(s.d * s.l);
  int ticks = 0;
  // CPU time per stage (thread clock), summed over the ticks.
  double step_s = 0.0, input_s = 0.0, jacobian_s = 0.0, strain_s = 0.0, gj_s = 0.0, solve_s = 0.0,
         total_s = 0.0, evaluations = 0.0, step_iterations = 0.0;
  for (auto _ : state) {
    const double t0 = threadCpuSeconds();
    step_iterations += s.model->step(action).iterations;  // the core steps it with the action
    const double t1 = threadCpuSeconds();
    const ControlInput in = s.input();
    const double t2 = threadCpuSeconds();
    action = controller.computeAction(in);
    const double t3 = threadCpuSeconds();
    const MpcStageTimes& st = controller.lastStageTimes();
    step_s += t1 - t0;
    input_s += t2 - t1;
    jacobian_s += st.jacobian;
    strain_s += st.strain;
    gj_s += st.strain_jacobian;
    solve_s += st.solve;
    evaluations += controller.lastResult().evaluations;
    total_s += t3 - t0;
    if (++ticks % 100 == 0) {  // back to the start: the state stays in the task's range
      state.PauseTiming();
      s.model->setState(q0, v0);
      controller.reset(s.d, s.l, s.model->markerCount());
      action.setZero();
      state.ResumeTiming();
    }
  }
  s.model->setState(q0, v0);
  const double per_tick = ticks > 0 ? 1e3 / ticks : 0.0;  // ms per tick
  state.counters["cpu_tick_ms"] = total_s * per_tick;
  state.counters["step_ms"] = step_s * per_tick;
  state.counters["features_ms"] = input_s * per_tick;
  state.counters["jacobian_ms"] = jacobian_s * per_tick;
  state.counters["strain_ms"] = strain_s * per_tick;
  state.counters["GJ_ms"] = gj_s * per_tick;
  state.counters["mpc_solve_ms"] = solve_s * per_tick;
  state.counters["evaluations"] = ticks > 0 ? evaluations / ticks : 0.0;
  state.counters["step_iterations"] = ticks > 0 ? step_iterations / ticks : 0.0;
}

void pretensionSolve(benchmark::State& state) {
  solveBench(state, Which::Pretension);
}
void liverSolve(benchmark::State& state) {
  solveBench(state, Which::Liver);
}
void pretensionTick(benchmark::State& state) {
  tickBench(state, Which::Pretension);
}
// The same with the Jacobian preconditioned by the kept Hessian factor (as the liver).
void pretensionTickHessian(benchmark::State& state) {
  tickBench(state, Which::PretensionHessian);
}
void liverTick(benchmark::State& state) {
  tickBench(state, Which::Liver);
}

BENCHMARK(pretensionSolve)->Arg(1)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK(liverSolve)->Arg(1)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK(pretensionTick)->Unit(benchmark::kMillisecond);
BENCHMARK(pretensionTickHessian)->Unit(benchmark::kMillisecond);
BENCHMARK(liverTick)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
