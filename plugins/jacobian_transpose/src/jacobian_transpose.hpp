// The authors' gradient law for simple cases (setup.md "Gradient law"):
//
//   velocity of contact c:  v_c = -gain * dL/dy_c,   dL/dy = (Phi^T dL/ds)^T J
//   action:                 a_c = v_c * dt, clipped to ||a_c|| <= limits.max_action_norm
//
// where J = dq/da is the model's deformation Jacobian (evaluated as one vector-Jacobian
// product, paper eq. 15), Phi the model's marker matrix and dL/ds the loss gradient at the
// measured markers. Units: L in m^2 (for distance-like features with unit weights), dL/dy in
// m, gain in 1/s, so gain * dL/dy is a velocity (m/s). The per-contact bound is the one the
// pipeline hands every controller (ControlInput::limits.max_action_norm: min(max_action_norm,
// max_speed * dt) of the pipeline's `limits:`); the law has no bound of its own.
//
// One-step prediction (predictedFeatures(), the core's tracking_error): the first-order
// change of the features under the action taken, with the same model Jacobian,
//
//   kappa_pred = kappa + dkappa/ds Phi J a,
//
// its rows (dkappa_i/ds Phi) J computed as one vector-Jacobian product each (o adjoint
// solves per step, o the number of feature components).
#pragma once

#include <memory>
#include <string>

#include "softafford/controller.hpp"
#include "softafford/deformation_model.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"

namespace softafford::jacobian_transpose {

struct JacobianTransposeOptions {
  double gain = 1.0;  ///< 1/s
  JacobianMode mode = JacobianMode::Static;
};

std::shared_ptr<const ParameterSchema> jacobianTransposeSchema();

class JacobianTransposeController : public Controller {
 public:
  JacobianTransposeController(const Value& params, const PluginContext& context);
  explicit JacobianTransposeController(JacobianTransposeOptions options);

  bool requiresModel() const override { return true; }
  /// Throws RuntimeFault without a model, on size mismatches, or when the model's
  /// vector-Jacobian product fails or does not converge.
  Vector computeAction(const ControlInput& input) override;
  std::string lastStatus() const override { return status_; }
  /// kappa + dkappa/ds Phi J a of the last step (o); empty before the first step.
  Vector predictedFeatures() const override { return prediction_; }

  /// dL/da of the last step (d*l), before gain and clipping.
  const Vector& lastLossGradient() const { return last_gradient_; }

 private:
  JacobianTransposeOptions options_;
  /// kappa + dkappa/ds Phi J a, each row of dkappa/ds Phi J by one VJP.
  Vector predict(const ControlInput& input, const Vector& action) const;

  Vector last_gradient_;
  Vector prediction_;
  std::string status_;
};

}  // namespace softafford::jacobian_transpose
