#include "softafford/testing/jacobian_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "softafford/config_error.hpp"

namespace softafford::testing {
namespace {

std::string shape(const Matrix& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

/// Fills the error fields of `result` from analytic A and numeric N (same shape).
void compare(const Matrix& analytic, const Matrix& numeric, double relative_floor,
             JacobianCheckResult& result) {
  result.max_relative_error = 0.0;
  result.max_absolute_error = 0.0;
  result.worst_row = result.worst_col = -1;
  if (analytic.size() == 0) return;
  const double scale = numeric.allFinite() ? numeric.cwiseAbs().maxCoeff() : 0.0;
  const double floor = std::max(relative_floor * scale, std::numeric_limits<double>::min());
  for (Index j = 0; j < analytic.cols(); ++j) {
    for (Index i = 0; i < analytic.rows(); ++i) {
      const double a = analytic(i, j), n = numeric(i, j);
      double abs_error, rel_error;
      if (!std::isfinite(a) || !std::isfinite(n)) {
        abs_error = rel_error = std::numeric_limits<double>::infinity();
      } else {
        abs_error = std::abs(a - n);
        rel_error = abs_error / std::max({std::abs(a), std::abs(n), floor});
      }
      result.max_absolute_error = std::max(result.max_absolute_error, abs_error);
      if (result.worst_row < 0 || rel_error > result.max_relative_error) {
        result.max_relative_error = rel_error;
        result.worst_row = i;
        result.worst_col = j;
        result.analytic_at_worst = a;
        result.numeric_at_worst = n;
      }
    }
  }
}

double stepFor(const Vector& x, const JacobianCheckOptions& options) {
  if (options.absolute_step > 0.0) return options.absolute_step;
  const double size = x.size() > 0 ? x.cwiseAbs().maxCoeff() : 0.0;
  return options.relative_step * (size > 0.0 ? size : 1.0);
}

/// Numeric Jacobian of f at x by central differences (+ Richardson), `rows` outputs.
Matrix centralDifferences(const std::function<Vector(const Vector&)>& f, const Vector& x,
                          Index rows, double h, bool richardson) {
  Matrix numeric(rows, x.size());
  auto difference = [&](Index j, double step) {
    Vector xp = x, xm = x;
    xp[j] += step;
    xm[j] -= step;
    const Vector fp = f(xp), fm = f(xm);
    if (fp.size() != rows || fm.size() != rows)
      throw std::invalid_argument("checkJacobian: f changed its output size under perturbation");
    return Vector((fp - fm) / (2.0 * step));
  };
  for (Index j = 0; j < x.size(); ++j) {
    const Vector coarse = difference(j, h);
    numeric.col(j) = richardson ? Vector((4.0 * difference(j, 0.5 * h) - coarse) / 3.0) : coarse;
  }
  return numeric;
}

}  // namespace

std::string JacobianCheckResult::describe() const {
  char text[320];
  std::snprintf(text, sizeof text,
                "max rel err %.3g at (%ld, %ld): analytic %.17g, numeric %.17g; max abs err %.3g;"
                " step %.3g",
                max_relative_error, static_cast<long>(worst_row), static_cast<long>(worst_col),
                analytic_at_worst, numeric_at_worst, max_absolute_error, step);
  return text;
}

JacobianCheckResult checkJacobian(const std::function<Vector(const Vector&)>& f, const Vector& x,
                                  const Matrix& analytic, const JacobianCheckOptions& options) {
  if (analytic.cols() != x.size()) {
    throw std::invalid_argument("checkJacobian: analytic Jacobian is " + shape(analytic) +
                                " but x has " + std::to_string(x.size()) + " entries");
  }
  const Vector f0 = f(x);
  if (analytic.rows() != f0.size()) {
    throw std::invalid_argument("checkJacobian: analytic Jacobian is " + shape(analytic) +
                                " but f(x) has " + std::to_string(f0.size()) + " entries");
  }
  JacobianCheckResult result;
  result.step = stepFor(x, options);
  result.numeric = centralDifferences(f, x, f0.size(), result.step, options.richardson);
  compare(analytic, result.numeric, options.relative_floor, result);
  return result;
}

JacobianCheckResult checkFeatureJacobian(const FeatureDescriptor& feature, const Vector& s,
                                         const JacobianCheckOptions& options) {
  return checkJacobian([&feature](const Vector& x) { return feature.value(x); }, s,
                       feature.jacobian(s), options);
}

JacobianCheckResult checkModelJacobian(DeformationModel& model, const Vector& action,
                                       JacobianMode mode, const JacobianCheckOptions& options) {
  const Vector q0 = model.positions(), v0 = model.velocities();
  auto solve = [&](const Vector& a) {
    model.setState(q0, v0);
    const SolveReport report = mode == JacobianMode::Step ? model.step(a) : model.solveStatic(a);
    if (!report.converged) {
      throw RuntimeFault(std::string("checkModelJacobian: ") + jacobianModeName(mode) +
                         " solve did not converge (" + report.method + ", " +
                         std::to_string(report.iterations) + " iterations, residual " +
                         std::to_string(report.residual) + "): " + report.message);
    }
    return Vector(model.positions());
  };
  JacobianCheckResult result;
  result.step = stepFor(action, options);
  result.numeric = centralDifferences(solve, action, q0.size(), result.step, options.richardson);

  solve(action);
  const Vector q1 = model.positions(), v1 = model.velocities();
  Matrix analytic;
  const SolveReport report = model.jacobian(mode, analytic);
  if (!report.converged) {
    throw RuntimeFault(std::string("checkModelJacobian: jacobian(") + jacobianModeName(mode) +
                       ") did not converge: " + report.message);
  }
  model.setState(q1, v1);
  if (analytic.rows() != result.numeric.rows() || analytic.cols() != result.numeric.cols()) {
    throw std::invalid_argument("checkModelJacobian: jacobian() returned " + shape(analytic) +
                                ", expected " + shape(result.numeric));
  }
  compare(analytic, result.numeric, options.relative_floor, result);
  return result;
}

JacobianCheckResult checkVectorJacobianProduct(DeformationModel& model, JacobianMode mode,
                                               const Vector& dL_dq) {
  Matrix J;
  SolveReport report = model.jacobian(mode, J);
  if (!report.converged) {
    throw RuntimeFault("checkVectorJacobianProduct: jacobian() did not converge: " +
                       report.message);
  }
  if (J.rows() != dL_dq.size()) {
    throw std::invalid_argument("checkVectorJacobianProduct: dL_dq has " +
                                std::to_string(dL_dq.size()) + " entries, J is " + shape(J));
  }
  Vector vjp;
  report = model.vectorJacobianProduct(mode, dL_dq, vjp);
  if (!report.converged) {
    throw RuntimeFault("checkVectorJacobianProduct: vectorJacobianProduct() did not converge: " +
                       report.message);
  }
  if (vjp.size() != J.cols()) {
    throw std::invalid_argument("checkVectorJacobianProduct: VJP has " +
                                std::to_string(vjp.size()) + " entries, expected " +
                                std::to_string(J.cols()));
  }
  JacobianCheckResult result;
  result.numeric = (J.transpose() * dL_dq).transpose();
  compare(vjp.transpose(), result.numeric, JacobianCheckOptions{}.relative_floor, result);
  return result;
}

}  // namespace softafford::testing
