// Building a consistent ControlInput by hand, for controllers' unit tests.
//
//   #include <softafford/testing/control_input_builder.hpp>
//   softafford::ControlInput input = softafford::testing::ControlInputBuilder(2, 2)
//       .model(*model)              // markers (Phi q) and contact positions from the model
//       .feature(*distance)         // kappa, kappa*, weights, dkappa/ds, loss from a feature
//       .maxActionNorm(2e-4)
//       .build();
//   const softafford::Vector a = controller.computeAction(input);
//
// build() fills every field the core fills in a run and checks that the sizes agree (d*e
// markers, e validity flags, o components in kappa, kappa*, weights and the rows of
// dkappa/ds, d*e columns, d*l contact positions and previous action); a disagreement throws
// std::invalid_argument naming the field. The loss is 1/2 (kappa - kappa*)^T Q (kappa -
// kappa*), Q = diag(weights), as the core computes it.
//
// Features: either given directly (features()), or from configured FeatureDescriptors
// (feature(), several calls stack them in `features:` order) evaluated at build(): kappa* =
// target(s0) at the reference markers s0 (reference(), default: the markers), then kappa =
// value(s) and dkappa/ds = jacobian(s) at the markers s, as the run loop does at its first
// step. In libsoftafford_sdk.
//
// ControlInput::features (the features at any marker vector, as the core sets it): with
// feature(), the stacked configured features themselves (they must outlive the input, as the
// model must); with features() given directly, their first-order expansion about the markers,
// kappa(s) = kappa + dkappa/ds (s - markers) (without features: o = 0). The function stays
// valid after the builder is gone (it is kept for the life of the process).
#pragma once

#include <optional>
#include <vector>

#include "softafford/controller.hpp"
#include "softafford/types.hpp"

namespace softafford {
class DeformationModel;
class FeatureDescriptor;
}  // namespace softafford

namespace softafford::testing {

class ControlInputBuilder {
 public:
  /// d (2 or 3) and the number of contacts l.
  ControlInputBuilder(int dimension, int contact_count);

  /// Control step, period (s); time = step * dt. Defaults: step 0, dt 0.01 s.
  ControlInputBuilder& step(int step, double dt = 0.01);
  /// Measured marker positions s (d*e, m). Default with model(): the model's markerPositions().
  ControlInputBuilder& markers(const Vector& s);
  /// e validity flags (default: all true).
  ControlInputBuilder& markerValid(std::vector<bool> valid);
  /// The markers the targets are resolved from (s0, d*e); default: markers().
  ControlInputBuilder& reference(const Vector& s0);
  /// kappa (o), kappa* (o), the diagonal of Q (o) and dkappa/ds (o x d*e), given directly.
  ControlInputBuilder& features(const Vector& kappa, const Vector& kappa_target,
                                const Vector& weights, const Matrix& dkappa_ds);
  /// Appends a configured feature, evaluated at build() (see above). Not with features().
  ControlInputBuilder& feature(FeatureDescriptor& feature);
  /// The model a model-based controller queries (kept by pointer: it must outlive the
  /// input). Also the default markers and contact positions.
  ControlInputBuilder& model(DeformationModel& model);
  /// Current tool positions (d*l, m). Default with model(): the contact nodes' positions,
  /// else zeros.
  ControlInputBuilder& contactPositions(const Vector& positions);
  /// The action applied in the last step (d*l, m); default zeros.
  ControlInputBuilder& previousAction(const Vector& action);
  /// The pipeline's limits (default: none, max_action_norm 0).
  ControlInputBuilder& limits(const ControlLimits& limits);
  /// Only the per-contact action-norm limit (m per step).
  ControlInputBuilder& maxActionNorm(double norm);

  /// The input; throws std::invalid_argument when sizes disagree or something needed is
  /// missing (no markers and no model).
  ControlInput build() const;

 private:
  ControlInput input_;
  std::optional<Vector> markers_, reference_, contact_positions_, previous_action_;
  std::optional<std::vector<bool>> marker_valid_;
  bool direct_features_ = false;
  std::vector<FeatureDescriptor*> features_;
  DeformationModel* model_ = nullptr;
};

}  // namespace softafford::testing
