#include "damped_least_squares.hpp"

#include <Eigen/Cholesky>
#include <cstdio>
#include <softafford/config_error.hpp>
#include <softafford/deformation_model.hpp>

namespace example {

using softafford::Matrix;
using softafford::RuntimeFault;
using softafford::Vector;

std::shared_ptr<const softafford::ParameterSchema> dampedLeastSquaresSchema() {
  auto schema = std::make_shared<softafford::ParameterSchema>();
  schema->real("damping").unit("kappa/m").defaultValue(0.01).greaterThan(0.0).doc(
      "lambda: damping of the least-squares step, in units of kappa per m of action");
  schema->real("gain").defaultValue(1.0).greaterThan(0.0).max(1.0).doc(
      "fraction of the damped Gauss-Newton step taken per control step (dimensionless)");
  return schema;
}

namespace {

/// The largest displacement of one contact per step (m) the pipeline allows; 0: no limit.
/// The only place this controller reads the pipeline's limits.
double actionNormLimit(const softafford::ControlInput& input) {
  return input.limits.max_action_norm;
}

}  // namespace

DampedLeastSquaresController::DampedLeastSquaresController(const softafford::Value& params,
                                                           const softafford::PluginContext& context)
    : name_(context.plugin_name.empty() ? "damped_least_squares" : context.plugin_name),
      damping_(params.getReal("damping")),
      gain_(params.getReal("gain")) {}

void DampedLeastSquaresController::reset(int dimension, int contact_count, int marker_count) {
  (void)marker_count;
  dimension_ = dimension;
  contact_count_ = contact_count;
  status_.clear();
}

Vector DampedLeastSquaresController::computeAction(const softafford::ControlInput& input) {
  const auto* model = input.model;
  if (model == nullptr) throw RuntimeFault(name_ + ": the pipeline gives no model");
  const int d = input.dimension, l = input.contact_count;
  if (d != dimension_ || l != contact_count_)
    throw RuntimeFault(name_ + ": reset() was told d = " + std::to_string(dimension_) + ", " +
                       std::to_string(contact_count_) + " contacts; the input has d = " +
                       std::to_string(d) + ", " + std::to_string(l));

  // J = dq/da (d*n x d*l) at the model's current state, quasi-static.
  Matrix J;
  const softafford::SolveReport report = input.model->jacobian(softafford::JacobianMode::Static, J);
  if (!report.converged && !report.fixed_budget)
    throw RuntimeFault(name_ + ": the model's Jacobian solve failed (" + report.method +
                       "): " + report.message);
  // J_k = dkappa/ds * Phi * J: how the features move per m of each contact's motion.
  const Matrix Jk = input.dkappa_ds * (input.model->markerMatrix() * J);
  if (Jk.rows() != input.kappa.size() || Jk.cols() != d * l)
    throw RuntimeFault(name_ + ": the feature Jacobian is " + std::to_string(Jk.rows()) + " x " +
                       std::to_string(Jk.cols()) + ", expected " +
                       std::to_string(input.kappa.size()) + " x " + std::to_string(d * l));

  // Damped Gauss-Newton step on L = 1/2 (kappa - kappa*)^T Q (kappa - kappa*).
  const auto Q = input.weights.asDiagonal();
  const Vector gradient = Jk.transpose() * (Q * (input.kappa - input.kappa_target));  // dL/da
  Matrix normal = Jk.transpose() * Q * Jk;
  normal.diagonal().array() += damping_ * damping_;
  Vector action = -gain_ * normal.ldlt().solve(gradient);

  // The limit: scale the whole action (not each contact apart) to keep its direction.
  double largest = 0.0;
  for (int c = 0; c < l; ++c) largest = std::max(largest, action.segment(d * c, d).norm());
  const double limit = actionNormLimit(input);
  const double scale = (limit > 0.0 && largest > limit) ? limit / largest : 1.0;
  action *= scale;

  char text[160];
  std::snprintf(text, sizeof(text), "|dL/da| %.3e, largest contact step %.3e m, scaled by %.3f",
                gradient.norm(), largest * scale, scale);
  status_ = text;
  return action;
}

}  // namespace example
