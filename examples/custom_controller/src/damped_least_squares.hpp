// Example controller plugin: damped least squares (Levenberg-Marquardt) on the task features.
//
// Each step it linearises the features in the action through the model,
//   J_k = dkappa/ds * Phi * J        (o x d*l; J = dq/da of the model, Phi = ds/dq),
// and takes the step that minimises the linearised loss plus a damping term,
//   a = -gain * (J_k^T Q J_k + lambda^2 I)^-1 J_k^T Q (kappa - kappa*),
// (with unit weights Q = I: a = -(J_k^T J_k + lambda^2 I)^-1 J_k^T (kappa - kappa*)), then
// scales the whole action down, keeping its direction, so that no contact moves more than
// the pipeline's max_action_norm in one step. J_k^T Q (kappa - kappa*) is the loss gradient
// dL/da (m^-1 times the loss unit).
//
// Units: a in m; lambda in units of kappa per m of action (1 for distance features, whose
// J_k is m/m), weighted like kappa by Q^1/2; gain is the fraction of the Gauss-Newton step
// taken per control step (1: the whole step, dimensionless, unlike jacobian_transpose's 1/s).
#pragma once

#include <memory>
#include <string>

#include <softafford/controller.hpp>
#include <softafford/parameter_schema.hpp>
#include <softafford/plugin_context.hpp>
#include <softafford/value.hpp>

namespace example {

std::shared_ptr<const softafford::ParameterSchema> dampedLeastSquaresSchema();

class DampedLeastSquaresController : public softafford::Controller {
 public:
  DampedLeastSquaresController(const softafford::Value& params,
                               const softafford::PluginContext& context);

  /// Needs the model's Jacobian: the pipeline must have a `model:`.
  bool requiresModel() const override { return true; }
  void reset(int dimension, int contact_count, int marker_count) override;
  /// Throws RuntimeFault without a model, on sizes that disagree with reset(), or when the
  /// model's Jacobian solve fails.
  softafford::Vector computeAction(const softafford::ControlInput& input) override;
  std::string lastStatus() const override { return status_; }

 private:
  std::string name_;
  double damping_ = 0.0;  // lambda
  double gain_ = 1.0;
  int dimension_ = 0, contact_count_ = 0;
  std::string status_;
};

}  // namespace example
