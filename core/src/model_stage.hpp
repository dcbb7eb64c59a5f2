// The run loop's model stage: the controller's model mirrors every applied action, so that
// model-based controllers see the commanded motion.
#pragma once

#include "softafford/deformation_model.hpp"
#include "softafford/log.hpp"

namespace softafford::core {

class ModelStage {
 public:
  /// `model` may be null (a model-free pipeline: step() does nothing). Owns neither.
  ModelStage(DeformationModel* model, Logger& logger) : model_(model), logger_(logger) {}
  /// Steps the model with the applied `action` (d*l, m) of control step `step`, and counts
  /// the outcome: a step that used its configured fixed iteration budget (expected, not a
  /// failure), or one that did not reach its tolerance (a warning; the first is logged).
  void step(const Vector& action, int step);
  int fixedBudgetSteps() const { return fixed_budget_; }
  int unconvergedSteps() const { return unconverged_; }

 private:
  DeformationModel* model_;
  Logger& logger_;
  int fixed_budget_ = 0;
  int unconverged_ = 0;
};

}  // namespace softafford::core
