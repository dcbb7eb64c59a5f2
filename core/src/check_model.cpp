#include "check_model.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <random>
#include <vector>

#include "json_writer.hpp"
#include "softafford/config_error.hpp"

namespace softafford::core {

namespace {

using Clock = std::chrono::steady_clock;

double elapsedMs(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> xs) {
  if (xs.empty()) return 0.0;
  std::sort(xs.begin(), xs.end());
  const size_t n = xs.size();
  return n % 2 ? xs[n / 2] : 0.5 * (xs[n / 2 - 1] + xs[n / 2]);
}

double boundingBoxDiagonal(const Mesh& mesh) {
  const int d = mesh.dimension, n = mesh.nodeCount();
  if (n == 0) return 1.0;
  Vector lo = mesh.rest.segment(0, d), hi = lo;
  for (int i = 1; i < n; ++i) {
    lo = lo.cwiseMin(mesh.rest.segment(d * i, d));
    hi = hi.cwiseMax(mesh.rest.segment(d * i, d));
  }
  const double diag = (hi - lo).norm();
  return diag > 0.0 ? diag : 1.0;
}

/// max_j ||A_j - B_j|| / ||B_j|| (absolute where B_j = 0).
double maxColumnRelError(const Matrix& A, const Matrix& B) {
  double worst = 0.0;
  for (Index j = 0; j < B.cols(); ++j) {
    const double scale = B.col(j).norm();
    worst = std::max(worst, (A.col(j) - B.col(j)).norm() / (scale > 0.0 ? scale : 1.0));
  }
  return worst;
}

/// Times `call` (median of `repeats` calls), returning the last result.
template <class Call>
auto timed(int repeats, double& ms, Call&& call) {
  std::vector<double> times;
  decltype(call()) result{};
  for (int r = 0; r < std::max(1, repeats); ++r) {
    const auto start = Clock::now();
    result = call();
    times.push_back(elapsedMs(start));
  }
  ms = median(times);
  return result;
}

/// One mode's forward map of a model from the fixed start (q0, v_start).
struct ForwardMap {
  DeformationModel& model;
  bool step;
  const Vector& q0;
  const Vector& v_start;
  SolveReport operator()(const Vector& a) const {
    model.setState(q0, v_start);
    return step ? model.step(a) : model.solveStatic(a);
  }
  /// Central differences of the map around a0 with step h; `all_converged` is cleared when a
  /// perturbed solve did not converge (a fixed budget counts as converged: that map is meant).
  Matrix differences(const Vector& a0, double h, bool* all_converged) const {
    Matrix fd(model.positions().size(), a0.size());
    for (Index j = 0; j < a0.size(); ++j) {
      Vector ap = a0, am = a0;
      ap(j) += h;
      am(j) -= h;
      const SolveReport rp = (*this)(ap);
      const Vector qp = model.positions();
      const SolveReport rm = (*this)(am);
      if (all_converged && !(rp.converged && rm.converged)) *all_converged = false;
      fd.col(j) = (qp - model.positions()) / (2.0 * h);
    }
    return fd;
  }
};

void setBounds(ModeCheckResult& out) {
  const double tau_j = out.jacobian.tolerance;
  const double tau = std::max(tau_j, out.vjp.tolerance);
  out.jacobian_bound = std::max(kJacobianFloor, kToleranceFactor * tau_j);
  out.vjp_bound = tau > 0.0 ? std::max(kVjpFloor, kToleranceFactor * tau) : kUnstatedVjpBound;
}

ModeCheckResult checkMode(DeformationModel& model, DeformationModel& reference, JacobianMode mode,
                          const Vector& q0, const Vector& v0, const Vector& a0, double h,
                          const Vector& g, int repeats) {
  ModeCheckResult out;
  const bool step = mode == JacobianMode::Step;
  const Vector v_start = step ? v0 : Vector::Zero(v0.size());
  const ForwardMap reference_map{reference, step, q0, v_start};
  const ForwardMap pipeline_map{model, step, q0, v_start};
  try {
    // 1. The converged map and its differences.
    out.reference_forward = reference_map(a0);
    const Vector q_star = reference.positions(), v_star = reference.velocities();
    out.reference_converged = out.reference_forward.converged;
    const Matrix fd = reference_map.differences(a0, h, &out.reference_converged);

    // 2. The pipeline's own solve, and how far it is from the converged map.
    out.forward = timed(repeats, out.forward_ms, [&] { return pipeline_map(a0); });
    if (!out.forward.converged) {
      MapGap& gap = out.pipeline;
      const Vector q_own = model.positions(), v_own = model.velocities();
      const int d = model.dimension();
      for (int i = 0; i < model.nodeCount(); ++i)
        gap.max_node_gap_m = std::max(gap.max_node_gap_m,
                                      (q_own.segment(d * i, d) - q_star.segment(d * i, d)).norm());
      const double moved = (q_star - q0).norm();
      gap.relative_gap = (q_own - q_star).norm() / (moved > 0.0 ? moved : 1.0);
      Matrix J_own;
      model.jacobian(mode, J_own);
      const Matrix fd_own = pipeline_map.differences(a0, h, nullptr);
      gap.map_derivative_gap = maxColumnRelError(fd_own, fd);
      gap.jacobian_vs_pipeline_map = maxColumnRelError(J_own, fd_own);
      gap.computed = true;
    }

    // 3. The derivatives under test, at the converged state.
    model.setState(q_star, v_star);
    Matrix J;
    out.jacobian = timed(repeats, out.jacobian_ms, [&] { return model.jacobian(mode, J); });
    Vector vjp;
    out.vjp = timed(repeats, out.vjp_ms, [&] { return model.vectorJacobianProduct(mode, g, vjp); });
    const Vector expected = J.transpose() * g;
    out.vjp_rel_error =
        expected.norm() > 0.0 ? (vjp - expected).norm() / expected.norm() : (vjp - expected).norm();
    out.jacobian_fd_max_rel_error = maxColumnRelError(J, fd);
    setBounds(out);
    out.ran = true;
  } catch (const RuntimeFault& e) {
    out.error = e.what();
  }
  return out;
}

void writeReport(JsonWriter& w, const SolveReport& r) {
  w.beginObject();
  w.field("method", r.method);
  w.field("iterations", r.iterations);
  w.field("residual", r.residual);
  w.field("tolerance", r.tolerance);
  w.field("converged", r.converged);
  w.field("fixed_budget", r.fixed_budget);
  w.field("message", r.message);
  w.endObject();
}

void writeGap(JsonWriter& w, const MapGap& gap) {
  w.beginObject();
  w.field("max_node_gap_m", gap.max_node_gap_m);
  w.field("relative_gap", gap.relative_gap);
  w.field("map_derivative_gap", gap.map_derivative_gap);
  w.field("jacobian_vs_pipeline_map", gap.jacobian_vs_pipeline_map);
  w.endObject();
}

void writeMode(JsonWriter& w, const ModeCheckResult& m) {
  w.beginObject();
  w.field("ran", m.ran);
  if (!m.error.empty()) w.field("error", m.error);
  if (m.ran) {
    w.field("passed", m.passed());
    w.field("jacobian_fd_max_rel_error", m.jacobian_fd_max_rel_error);
    w.field("jacobian_bound", m.jacobian_bound);
    w.field("vjp_rel_error", m.vjp_rel_error);
    w.field("vjp_bound", m.vjp_bound);
    w.field("reference_converged", m.reference_converged);
    w.field("solver_iterations", m.forward.iterations);
    w.key("forward");
    writeReport(w, m.forward);
    w.key("reference_forward");
    writeReport(w, m.reference_forward);
    w.key("jacobian");
    writeReport(w, m.jacobian);
    w.key("vjp");
    writeReport(w, m.vjp);
    if (m.pipeline.computed) {
      w.key("pipeline_vs_converged");
      writeGap(w, m.pipeline);
    }
  }
  w.endObject();
}

}  // namespace

std::string CheckModelReport::verdict() const {
  if (passed()) return "passed";
  // A derivative that is wrong where the reference is sound is a failure even if the other
  // mode could not be judged.
  for (const ModeCheckResult* m : {&step, &statics})
    if (m->conclusive() && !m->passed()) return "FAILED";
  return conclusive() ? "FAILED" : "inconclusive";
}

CheckModelReport checkModel(DeformationModel& model, DeformationModel& reference,
                            const CheckModelOptions& options) {
  CheckModelReport report;
  const Mesh& mesh = model.mesh();
  if (reference.nodeCount() != model.nodeCount() || reference.dimension() != model.dimension())
    throw RuntimeFault("check-model: the reference instance has another mesh");
  report.dimension = mesh.dimension;
  report.nodes = mesh.nodeCount();
  report.elements = mesh.elementCount();
  report.contacts = model.contactCount();
  report.fixed = static_cast<int>(model.fixedNodes().size());
  const double diag = boundingBoxDiagonal(mesh);
  report.fd_step = options.fd_step > 0.0 ? options.fd_step : 1e-5 * diag;
  report.reference_tolerance =
      options.reference_tolerance > 0.0 ? options.reference_tolerance : 1e-6 * report.fd_step;
  reference.setContacts(model.contactNodes());
  report.reference_solver = reference.convergeForwardSolves(report.reference_tolerance);
  const Index na = static_cast<Index>(mesh.dimension) * model.contactCount();

  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> n01;
  Vector a0 = options.action;
  if (a0.size() == 0) {
    a0.resize(na);
    for (int j = 0; j < model.contactCount(); ++j) {
      Vector dir(mesh.dimension);
      for (int k = 0; k < mesh.dimension; ++k) dir(k) = n01(rng);
      a0.segment(mesh.dimension * j, mesh.dimension) = 1e-3 * diag * dir.normalized();
    }
  }
  if (a0.size() != na)
    throw RuntimeFault("check-model: the action has " + std::to_string(a0.size()) +
                       " components, the model expects d*l = " + std::to_string(na));
  Vector g(static_cast<Index>(mesh.dimension) * mesh.nodeCount());
  for (Index i = 0; i < g.size(); ++i) g(i) = n01(rng);

  const Vector q0 = model.positions(), v0 = model.velocities();
  const int repeats = options.timing_repeats;
  const double h = report.fd_step;
  report.step = checkMode(model, reference, JacobianMode::Step, q0, v0, a0, h, g, repeats);
  report.statics = checkMode(model, reference, JacobianMode::Static, q0, v0, a0, h, g, repeats);
  model.setState(q0, v0);
  reference.setState(q0, v0);
  return report;
}

std::string checkModelJson(const CheckModelReport& report) {
  JsonWriter w;
  w.beginObject();
  w.field("verdict", report.verdict());
  w.field("dimension", report.dimension);
  w.field("nodes", report.nodes);
  w.field("elements", report.elements);
  w.field("contacts", report.contacts);
  w.field("fixed_nodes", report.fixed);
  w.field("fd_step", report.fd_step);
  w.key("reference").beginObject();
  w.field("forward_solver", report.reference_solver.empty()
                                ? std::string("the model as configured (it offers no converging "
                                              "solver: convergeForwardSolves)")
                                : report.reference_solver);
  w.field("tolerance_m", report.reference_solver.empty() ? 0.0 : report.reference_tolerance);
  w.field("converged", report.step.reference_converged && report.statics.reference_converged);
  w.endObject();
  w.key("modes");
  w.beginObject();
  w.key("step");
  writeMode(w, report.step);
  w.key("static");
  writeMode(w, report.statics);
  w.endObject();
  // The summary keys of `softafford check-model`, beside the details above.
  w.key("jacobian_fd_max_rel_error").beginObject();
  w.field("step", report.step.jacobian_fd_max_rel_error);
  w.field("static", report.statics.jacobian_fd_max_rel_error);
  w.endObject();
  w.field("vjp_rel_error", std::max(report.step.vjp_rel_error, report.statics.vjp_rel_error));
  w.key("bounds").beginObject();
  w.field("jacobian_step", report.step.jacobian_bound);
  w.field("jacobian_static", report.statics.jacobian_bound);
  w.field("vjp_step", report.step.vjp_bound);
  w.field("vjp_static", report.statics.vjp_bound);
  w.field("rule",
          "jacobian: max(1e-5, 100 tau_J); vjp: max(1e-12, 100 max(tau_J, tau_VJP)), or 1e-8 "
          "when no tolerance is stated; tau: SolveReport::tolerance of the solves");
  w.endObject();
  if (report.step.pipeline.computed || report.statics.pipeline.computed) {
    // The pipeline's forward solve did not converge (e.g. a fixed iteration budget): how far
    // its map is from the converged one, which the verdict is about.
    w.key("pipeline_vs_converged").beginObject();
    if (report.step.pipeline.computed) {
      w.key("step");
      writeGap(w, report.step.pipeline);
    }
    if (report.statics.pipeline.computed) {
      w.key("static");
      writeGap(w, report.statics.pipeline);
    }
    w.endObject();
  }
  w.key("solver_iterations").beginObject();
  w.field("step", report.step.forward.iterations);
  w.field("solve_static", report.statics.forward.iterations);
  w.field("jacobian_step", report.step.jacobian.iterations);
  w.field("jacobian_static", report.statics.jacobian.iterations);
  w.field("vjp", report.step.vjp.iterations);
  w.endObject();
  w.key("timing_ms");
  w.beginObject();
  w.field("step", report.step.forward_ms);
  w.field("solve_static", report.statics.forward_ms);
  w.field("jacobian_step", report.step.jacobian_ms);
  w.field("jacobian_static", report.statics.jacobian_ms);
  w.field("vjp", report.step.vjp_ms);
  w.field("vjp_static", report.statics.vjp_ms);
  w.endObject();
  w.endObject();
  return w.str();
}

}  // namespace softafford::core
