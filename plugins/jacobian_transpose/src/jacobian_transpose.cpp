#include "jacobian_transpose.hpp"

#include <algorithm>
#include <cstdio>

#include "softafford/config_error.hpp"

namespace softafford::jacobian_transpose {
namespace {

constexpr auto kJacobianModes =
    choiceTable<JacobianMode>({{"static", JacobianMode::Static}, {"step", JacobianMode::Step}});

}  // namespace

std::shared_ptr<const ParameterSchema> jacobianTransposeSchema() {
  auto schema = std::make_shared<ParameterSchema>();
  schema->real("gain").unit("1/s").defaultValue(1.0).greaterThan(0.0).doc(
      "contact velocity per unit loss gradient: v = -gain * dL/dy (dL/dy in m for a "
      "loss in m^2)");
  schema->choice("jacobian", kJacobianModes, JacobianMode::Static)
      .doc(
          "static: quasi-static equilibrium sensitivity; step: sensitivity of one implicit "
          "step (paper eq. 15, inertia included)");
  return schema;
}

namespace {

JacobianTransposeOptions optionsFrom(const Value& params) {
  JacobianTransposeOptions options;
  options.gain = params.getReal("gain");
  options.mode = kJacobianModes.read(params, "jacobian", "jacobian_transpose");
  return options;
}

}  // namespace

JacobianTransposeController::JacobianTransposeController(const Value& params,
                                                         const PluginContext& context)
    : options_(optionsFrom(params)) {
  (void)context;
}

JacobianTransposeController::JacobianTransposeController(JacobianTransposeOptions options)
    : options_(options) {}

Vector JacobianTransposeController::predict(const ControlInput& input, const Vector& action) const {
  const SparseMatrix& phi = input.model->markerMatrix();
  const Index o = input.dkappa_ds.rows();
  if (input.kappa.size() != o || input.dkappa_ds.cols() != phi.rows())
    throw RuntimeFault("jacobian_transpose: kappa (" + std::to_string(input.kappa.size()) +
                       ") and dkappa/ds (" + std::to_string(o) + " x " +
                       std::to_string(input.dkappa_ds.cols()) + ") do not fit the model's " +
                       std::to_string(phi.rows()) + " marker coordinates");
  Vector prediction = input.kappa;
  for (Index i = 0; i < o; ++i) {
    const Vector dkappa_dq = phi.transpose() * input.dkappa_ds.row(i).transpose();
    Vector dkappa_da;
    const SolveReport report =
        input.model->vectorJacobianProduct(options_.mode, dkappa_dq, dkappa_da);
    if (!report.converged || dkappa_da.size() != action.size() || !dkappa_da.allFinite())
      throw RuntimeFault(
          "jacobian_transpose: the model's vector-Jacobian product for the "
          "prediction of feature component " +
          std::to_string(i) + " failed (" + report.method + "): " + report.message);
    prediction[i] += dkappa_da.dot(action);
  }
  return prediction;
}

Vector JacobianTransposeController::computeAction(const ControlInput& input) {
  ModelQuery* model = input.model;
  if (model == nullptr) throw RuntimeFault("jacobian_transpose: the pipeline gives no model");
  const int d = input.dimension;
  const Vector dL_ds = input.lossGradientMarkers();
  const SparseMatrix& phi = model->markerMatrix();
  if (phi.rows() != dL_ds.size())
    throw RuntimeFault("jacobian_transpose: the model has " + std::to_string(phi.rows()) +
                       " marker coordinates but the loss gradient has " +
                       std::to_string(dL_ds.size()));
  if (model->contactCount() * d != d * input.contact_count)
    throw RuntimeFault("jacobian_transpose: the model drives " +
                       std::to_string(model->contactCount()) + " contacts, the pipeline " +
                       std::to_string(input.contact_count));

  const Vector dL_dq = phi.transpose() * dL_ds;
  Vector dL_da;
  const SolveReport report = model->vectorJacobianProduct(options_.mode, dL_dq, dL_da);
  if (!report.converged)
    throw RuntimeFault(
        "jacobian_transpose: the model's vector-Jacobian product did not "
        "converge (" +
        report.method + ", " + std::to_string(report.iterations) +
        " iterations): " + report.message);
  if (dL_da.size() != d * input.contact_count || !dL_da.allFinite())
    throw RuntimeFault("jacobian_transpose: the model returned an invalid loss gradient");
  last_gradient_ = dL_da;

  // The pipeline's per-step bound, min(max_action_norm, max_speed * dt) of its `limits:`;
  // none (0) only in a hand-built input.
  const double bound = input.limits.max_action_norm;
  Vector action = -options_.gain * input.dt * dL_da;
  int clipped = 0;
  for (int c = 0; c < input.contact_count; ++c) {
    auto a_c = action.segment(d * c, d);
    const double norm = a_c.norm();
    if (bound > 0.0 && norm > bound) {
      a_c *= bound / norm;
      ++clipped;
    }
  }
  prediction_ = predict(input, action);
  char text[160];
  std::snprintf(text, sizeof(text), "|dL/da| %.3e m, %d/%d clipped to %.2e m, vjp %d it",
                dL_da.norm(), clipped, input.contact_count, bound, report.iterations);
  status_ = text;
  return action;
}

}  // namespace softafford::jacobian_transpose
