// The control stage: the ControlInput a controller sees (what the other stages hold, the
// previous applied action, the limits, the model only when it asks for one).
#include "control_stage.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace softafford::core {
namespace {

/// Keeps the input of its last step; returns a fixed action; counts resets.
class RecordingController final : public Controller {
 public:
  explicit RecordingController(bool requires_model) : requires_model_(requires_model) {}
  bool requiresModel() const override { return requires_model_; }
  void reset(int dimension, int contacts, int markers) override {
    ++resets;
    reset_sizes = {dimension, contacts, markers};
  }
  Vector computeAction(const ControlInput& input) override {
    seen = input;
    saw_model = input.model != nullptr;
    return Vector::Constant(input.dimension * input.contact_count, 1e-4 * (input.step + 1));
  }
  ControlInput seen;
  bool saw_model = false;
  int resets = 0;
  std::vector<int> reset_sizes;

 private:
  bool requires_model_;
};

struct Observed {
  Vector markers = Vector::Constant(4, 0.05);
  std::vector<bool> valid = {true, false};
  FeatureValues features;
  Vector target = Vector::Constant(1, 0.12);
  Vector weights = Vector::Constant(1, 2.0);
  Vector tools = Vector::Constant(4, 0.5);
  Observed() {
    features.kappa = Vector::Constant(1, 0.1);
    features.dkappa_ds = Matrix::Ones(1, 4);
    features.loss = 4e-4;
  }
  ControlObservation at(int step, double t) const {
    return {step, t, markers, valid, features, target, weights, tools};
  }
};

TEST(ControlStage, FillsTheControlInputFromTheStepAndRemembersTheAppliedAction) {
  RecordingController controller(false);
  ControlLimits limits;
  limits.max_action_norm = 3e-4;
  const FeatureStack features;
  ControlStage stage(controller, nullptr, features, limits, 0.01, 2, 2, 2);
  EXPECT_EQ(controller.resets, 1);
  EXPECT_EQ(controller.reset_sizes, (std::vector<int>{2, 2, 2}));
  const Observed o;
  Vector action = stage.compute(o.at(0, 0.0));
  EXPECT_EQ(action, Vector::Constant(4, 1e-4));
  const ControlInput& in = controller.seen;
  EXPECT_EQ(in.step, 0);
  EXPECT_EQ(in.dt, 0.01);
  EXPECT_EQ(in.dimension, 2);
  EXPECT_EQ(in.contact_count, 2);
  EXPECT_EQ(in.markers, o.markers);
  EXPECT_EQ(in.marker_valid, o.valid);
  EXPECT_EQ(in.kappa, o.features.kappa);
  EXPECT_EQ(in.kappa_target, o.target);
  EXPECT_EQ(in.weights, o.weights);
  EXPECT_EQ(in.dkappa_ds, o.features.dkappa_ds);
  EXPECT_EQ(in.loss, 4e-4);
  EXPECT_EQ(in.contact_positions, o.tools);
  EXPECT_EQ(in.previous_action, Vector::Zero(4));  // nothing applied yet
  EXPECT_EQ(in.limits.max_action_norm, 3e-4);
  EXPECT_FALSE(controller.saw_model);
  EXPECT_EQ(in.features, &features);  // the pipeline's features, for predicted markers

  action[0] = -7e-5;  // say the safety filter changed it: the applied one is remembered
  stage.applied(action);
  stage.compute(o.at(1, 0.01));
  EXPECT_EQ(controller.seen.step, 1);
  EXPECT_EQ(controller.seen.time, 0.01);
  EXPECT_EQ(controller.seen.previous_action, action);
}

TEST(ControlStage, AModelFreeControllerGetsNoModelEvenWhenThePipelineHasOne) {
  // Any non-null pointer stands for the pipeline's model: the stage only passes it on.
  auto* model = reinterpret_cast<DeformationModel*>(std::uintptr_t{0x1000});
  const Observed o;
  RecordingController free_controller(false), based_controller(true);
  const FeatureStack features;
  ControlStage model_free(free_controller, model, features, {}, 0.01, 2, 2, 2);
  model_free.compute(o.at(0, 0.0));
  EXPECT_FALSE(free_controller.saw_model);
  ControlStage model_based(based_controller, model, features, {}, 0.01, 2, 2, 2);
  model_based.compute(o.at(0, 0.0));
  EXPECT_TRUE(based_controller.saw_model);
}

}  // namespace
}  // namespace softafford::core
