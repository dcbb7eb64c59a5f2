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

ModeCheckResult checkMode(DeformationModel& model, JacobianMode mode, const Vector& q0,
                          const Vector& v0, const Vector& a0, double h, const Vector& g,
                          int repeats) {
  ModeCheckResult out;
  const bool step = mode == JacobianMode::Step;
  const Vector v_start = step ? v0 : Vector::Zero(v0.size());
  auto forward = [&](const Vector& a) {
    model.setState(q0, v_start);
    return step ? model.step(a) : model.solveStatic(a);
  };
  try {
    std::vector<double> times;
    for (int r = 0; r < std::max(1, repeats); ++r) {
      const auto start = Clock::now();
      out.forward = forward(a0);
      times.push_back(elapsedMs(start));
    }
    out.forward_ms = median(times);
    const Vector q1 = model.positions(), v1 = model.velocities();

    Matrix J;
    times.clear();
    for (int r = 0; r < std::max(1, repeats); ++r) {
      const auto start = Clock::now();
      out.jacobian = model.jacobian(mode, J);
      times.push_back(elapsedMs(start));
    }
    out.jacobian_ms = median(times);

    Vector vjp;
    times.clear();
    for (int r = 0; r < std::max(1, repeats); ++r) {
      const auto start = Clock::now();
      out.vjp = model.vectorJacobianProduct(mode, g, vjp);
      times.push_back(elapsedMs(start));
    }
    out.vjp_ms = median(times);
    const Vector expected = J.transpose() * g;
    out.vjp_rel_error =
        expected.norm() > 0.0 ? (vjp - expected).norm() / expected.norm() : (vjp - expected).norm();

    double worst = 0.0;
    for (Index j = 0; j < a0.size(); ++j) {
      Vector ap = a0, am = a0;
      ap(j) += h;
      am(j) -= h;
      const SolveReport rp = forward(ap);
      const Vector qp = model.positions();
      const SolveReport rm = forward(am);
      const Vector qm = model.positions();
      out.forward_converged_in_fd = out.forward_converged_in_fd && rp.converged && rm.converged;
      const Vector fd = (qp - qm) / (2.0 * h);
      const double scale = fd.norm();
      const double err = (J.col(j) - fd).norm() / (scale > 0.0 ? scale : 1.0);
      worst = std::max(worst, err);
    }
    out.jacobian_fd_max_rel_error = worst;
    model.setState(q1, v1);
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
  w.field("converged", r.converged);
  w.field("message", r.message);
  w.endObject();
}

void writeMode(JsonWriter& w, const ModeCheckResult& m) {
  w.beginObject();
  w.field("ran", m.ran);
  if (!m.error.empty()) w.field("error", m.error);
  if (m.ran) {
    w.field("jacobian_fd_max_rel_error", m.jacobian_fd_max_rel_error);
    w.field("vjp_rel_error", m.vjp_rel_error);
    w.field("forward_converged_in_fd", m.forward_converged_in_fd);
    w.field("solver_iterations", m.forward.iterations);
    w.key("forward");
    writeReport(w, m.forward);
    w.key("jacobian");
    writeReport(w, m.jacobian);
    w.key("vjp");
    writeReport(w, m.vjp);
  }
  w.endObject();
}

}  // namespace

CheckModelReport checkModel(DeformationModel& model, const CheckModelOptions& options) {
  CheckModelReport report;
  const Mesh& mesh = model.mesh();
  report.dimension = mesh.dimension;
  report.nodes = mesh.nodeCount();
  report.elements = mesh.elementCount();
  report.contacts = model.contactCount();
  report.fixed = static_cast<int>(model.fixedNodes().size());
  const double diag = boundingBoxDiagonal(mesh);
  report.fd_step = options.fd_step > 0.0 ? options.fd_step : 1e-5 * diag;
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
  report.step =
      checkMode(model, JacobianMode::Step, q0, v0, a0, report.fd_step, g, options.timing_repeats);
  report.statics =
      checkMode(model, JacobianMode::Static, q0, v0, a0, report.fd_step, g, options.timing_repeats);
  model.setState(q0, v0);
  return report;
}

std::string checkModelJson(const CheckModelReport& report) {
  JsonWriter w;
  w.beginObject();
  w.field("dimension", report.dimension);
  w.field("nodes", report.nodes);
  w.field("elements", report.elements);
  w.field("contacts", report.contacts);
  w.field("fixed_nodes", report.fixed);
  w.field("fd_step", report.fd_step);
  w.key("modes");
  w.beginObject();
  w.key("step");
  writeMode(w, report.step);
  w.key("static");
  writeMode(w, report.statics);
  w.endObject();
  // The summary keys of `softafford check-model` (issue contract), beside the details above.
  w.key("jacobian_fd_max_rel_error").beginObject();
  w.field("step", report.step.jacobian_fd_max_rel_error);
  w.field("static", report.statics.jacobian_fd_max_rel_error);
  w.endObject();
  w.field("vjp_rel_error", std::max(report.step.vjp_rel_error, report.statics.vjp_rel_error));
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
