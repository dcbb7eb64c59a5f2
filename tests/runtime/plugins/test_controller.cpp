// Test-only Controller: gradient descent on the loss, through the model's VJP
// (use_model: true) or model-free (each contact moves against the mean marker gradient),
// with injected bad actions (oversize, NaN) for safety-filter tests, a fault that reports the
// limits the core handed it (report_limits), and an optional status line (`status`) for the
// log's controller_status.csv.
#include <cstdio>

#include "softafford/plugin.hpp"

namespace softafford::testing_plugins {
namespace {

enum class Injection { None, Oversize, NaN, ReportLimits };
constexpr auto kInjections = choiceTable<Injection>(
    {{"none", Injection::None}, {"oversize", Injection::Oversize}, {"nan", Injection::NaN},
     {"report_limits", Injection::ReportLimits}});

std::shared_ptr<const ParameterSchema> schema() {
  auto s = std::make_shared<ParameterSchema>();
  s->boolean("use_model").defaultValue(false).doc("descend through the model's VJP");
  s->real("gain").defaultValue(0.5).greaterThan(0).doc("step = -gain * gradient");
  s->choice("inject", kInjections, Injection::None)
      .doc(
          "return a bad action from step inject_after on (report_limits: throw a fault naming "
          "ControlInput::limits)");
  s->integer("inject_after").defaultValue(0).min(0).doc("first step with the injected action");
  s->string("status").defaultValue("").doc(
      "if set, lastStatus() is \"<status> step <k>, |a| <norm> m\" (empty: no status)");
  return s;
}

class GradientController final : public Controller {
 public:
  GradientController(const Value& params, const PluginContext&)
      : use_model_(params.getBool("use_model")),
        gain_(params.getReal("gain")),
        inject_(kInjections.read(params, "inject")),
        inject_after_(static_cast<int>(params.getInt("inject_after"))),
        status_prefix_(params.getString("status")) {}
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
    if (in.step >= inject_after_ && inject_ == Injection::ReportLimits) {
      char text[200];
      std::snprintf(text, sizeof(text), "limits: max_action_norm %.17g, strain ",
                    in.limits.max_action_norm);
      std::string report = text;
      if (in.limits.strain) {
        std::snprintf(text, sizeof(text), "%s [%.17g, %.17g]",
                      strainMeasureName(in.limits.strain->measure), in.limits.strain->min,
                      in.limits.strain->max);
        report += text;
      } else {
        report += "none";
      }
      throw RuntimeFault(report);
    }
    if (in.step >= inject_after_) {
      if (inject_ == Injection::Oversize) action.setConstant(1.0);
      if (inject_ == Injection::NaN) action[0] = std::numeric_limits<double>::quiet_NaN();
    }
    if (!status_prefix_.empty()) {
      char norm[32];
      std::snprintf(norm, sizeof(norm), "%.3e", action.norm());
      status_ = status_prefix_ + " step " + std::to_string(in.step) + ", |a| " + norm + " m";
    }
    return action;
  }
  std::string lastStatus() const override { return status_; }

 private:
  bool use_model_;
  double gain_;
  Injection inject_;
  int inject_after_;
  std::string status_prefix_, status_;
};

}  // namespace
}  // namespace softafford::testing_plugins

// The schema function is passed as plain `schema` on purpose: SOFTAFFORD_PLUGIN once declared
// a local of that name, so `schema` failed to compile with an obscure error. The CLI test
// `Cli.PluginsListsKindsAndRefusesBrokenOnesClearly` reads this schema back (`gain`).
using softafford::testing_plugins::schema;
SOFTAFFORD_PLUGIN(softafford::Controller, softafford::testing_plugins::GradientController,
                  "test_controller", "0.1.0", "test only: gradient descent on the loss", schema)
