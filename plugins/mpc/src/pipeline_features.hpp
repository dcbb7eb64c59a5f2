// PipelineFeatures: the pipeline's feature stack (ControlInput::features, the SDK's
// FeatureFunction) as the MPC library's FeatureEvaluator, so that the horizon cost evaluates
// kappa and dkappa/ds at every PREDICTED marker vector (feature_evaluator.hpp).
#pragma once

#include "feature_evaluator.hpp"
#include "softafford/feature_function.hpp"

namespace softafford::mpc {

class PipelineFeatures : public FeatureEvaluator {
 public:
  /// `features` must outlive this object (ControlInput::features: one computeAction()).
  explicit PipelineFeatures(const FeatureFunction& features) : features_(features) {}
  int size() const override { return features_.size(); }
  void evaluate(const Vector& s, Vector& kappa, Matrix& dkappa_ds) const override {
    kappa = features_.value(s);
    dkappa_ds = features_.jacobian(s);
  }

 private:
  const FeatureFunction& features_;
};

}  // namespace softafford::mpc
