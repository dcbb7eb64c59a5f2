// Test-only Controller: gradient descent on the loss, through the model's VJP
// (use_model: true) or model-free (each contact moves against the mean marker gradient),
// with injected bad actions (oversize, NaN) for safety-filter tests.
#include "softafford/plugin.hpp"

namespace softafford::testing_plugins {
namespace {

std::shared_ptr<const ParameterSchema> schema() {
  auto s = std::make_shared<ParameterSchema>();
  s->boolean("use_model").defaultValue(false).doc("descend through the model's VJP");
  s->real("gain").defaultValue(0.5).greaterThan(0).doc("step = -gain * gradient");
  s->choice("inject", {"none", "oversize", "nan"})
      .defaultValue("none")
      .doc("return a bad action from step inject_after on");
  s->integer("inject_after").defaultValue(0).min(0).doc("first step with the injected action");
  return s;
}

class GradientController final : public Controller {
 public:
  GradientController(const Value& params, const PluginContext&)
      : use_model_(params.getBool("use_model")),
        gain_(params.getReal("gain")),
        inject_(params.getString("inject")),
        inject_after_(static_cast<int>(params.getInt("inject_after"))) {}
  bool requiresModel() const override { return use_model_; }
  Vector computeAction(const ControlInput& in) override {
    const int d = in.dimension, l = in.contact_count;
    const Vector dL_ds = in.lossGradientMarkers();
    Vector action = Vector::Zero(d * l);
    if (use_model_) {
      const Vector dL_dq = in.model->markerMatrix().transpose() * dL_ds;
      Vector dL_da;
      in.model->vectorJacobianProduct(JacobianMode::Static, dL_dq, dL_da);
      action = -gain_ * dL_da;
    } else {
      const int e = static_cast<int>(dL_ds.size()) / d;
      Vector mean = Vector::Zero(d);
      for (int i = 0; i < e; ++i) mean += dL_ds.segment(d * i, d) / e;
      for (int j = 0; j < l; ++j) action.segment(d * j, d) = -gain_ * mean;
    }
    if (in.step >= inject_after_) {
      if (inject_ == "oversize") action.setConstant(1.0);
      if (inject_ == "nan") action[0] = std::numeric_limits<double>::quiet_NaN();
    }
    return action;
  }

 private:
  bool use_model_;
  double gain_;
  std::string inject_;
  int inject_after_;
};

}  // namespace
}  // namespace softafford::testing_plugins

// The schema function is passed as plain `schema` on purpose: SOFTAFFORD_PLUGIN once declared
// a local of that name, so `schema` failed to compile with an obscure error. The CLI test
// `Cli.PluginsListsKindsAndRefusesBrokenOnesClearly` reads this schema back (`gain`).
using softafford::testing_plugins::schema;
SOFTAFFORD_PLUGIN(softafford::Controller, softafford::testing_plugins::GradientController,
                  "test_controller", "0.1.0", "test only: gradient descent on the loss", schema)
