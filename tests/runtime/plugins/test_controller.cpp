// Test-only Controller: gradient descent on the loss, through the model's VJP
// (use_model: true) or model-free (each contact moves against the mean marker gradient),
// with injected bad actions (oversize, NaN) for safety-filter tests, a fault that reports the
// limits the core handed it (report_limits), an optional status line (`status`) for the
// log's controller_status.csv, a one-step prediction of the features (`predict`, for the
// core's tracking_error) and per-step metrics (`metrics`, the core's controller.NAME columns).
#include <cmath>
#include <cstdio>
#include <limits>

#include "softafford/plugin.hpp"

namespace softafford::testing_plugins {
namespace {

enum class Injection { None, Oversize, NaN, ReportLimits };
constexpr auto kInjections = choiceTable<Injection>({{"none", Injection::None},
                                                     {"oversize", Injection::Oversize},
                                                     {"nan", Injection::NaN},
                                                     {"report_limits", Injection::ReportLimits}});

enum class Prediction { None, Linear, LinearOffset, WrongSize };
constexpr auto kPredictions = choiceTable<Prediction>({{"none", Prediction::None},
                                                       {"linear", Prediction::Linear},
                                                       {"linear_offset", Prediction::LinearOffset},
                                                       {"wrong_size", Prediction::WrongSize}});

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
  s->choice("predict", kPredictions, Prediction::None)
      .doc(
          "predictedFeatures(): none; linear = kappa + dkappa/ds Phi J a (model needed; each "
          "contact's action is then saturated at limits.max_action_norm so that the prediction "
          "is for the action applied); linear_offset = linear + predict_offset in every "
          "component; wrong_size = linear with one extra entry (a fault)");
  s->real("predict_offset").defaultValue(0.0).doc("the constant of predict: linear_offset");
  s->boolean("metrics").defaultValue(false).doc(
      "report metrics action_norm (|a|, m), step (k) and odd_step (k on odd steps, NaN on even "
      "ones)");
  s->boolean("metrics_wrong_size")
      .defaultValue(false)
      .doc("with metrics: lastMetrics() leaves out its last value (a fault)");
  return s;
}

class GradientController final : public Controller {
 public:
  GradientController(const Value& params, const PluginContext&)
      : use_model_(params.getBool("use_model")),
        gain_(params.getReal("gain")),
        inject_(kInjections.read(params, "inject")),
        inject_after_(static_cast<int>(params.getInt("inject_after"))),
        status_prefix_(params.getString("status")),
        predict_(kPredictions.read(params, "predict")),
        predict_offset_(params.getReal("predict_offset")),
        metrics_(params.getBool("metrics")),
        metrics_wrong_size_(params.getBool("metrics_wrong_size")) {}
  bool requiresModel() const override { return use_model_ || predict_ != Prediction::None; }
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
    if (predict_ != Prediction::None) predict(in, action);
    if (metrics_) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      metrics_values_ = {action.norm(), double(in.step), in.step % 2 == 1 ? double(in.step) : nan};
      if (metrics_wrong_size_) metrics_values_.pop_back();
    }
    if (!status_prefix_.empty()) {
      char norm[32];
      std::snprintf(norm, sizeof(norm), "%.3e", action.norm());
      status_ = status_prefix_ + " step " + std::to_string(in.step) + ", |a| " + norm + " m";
    }
    return action;
  }
  std::string lastStatus() const override { return status_; }
  Vector predictedFeatures() const override { return prediction_; }
  std::vector<std::string> metricNames() const override {
    if (!metrics_) return {};
    return {"action_norm", "step", "odd_step"};
  }
  std::vector<double> lastMetrics() const override { return metrics_values_; }

 private:
  /// Saturates `action` per contact at the per-step bound, then predicts kappa after it.
  void predict(const ControlInput& in, Vector& action) {
    const int d = in.dimension;
    const double bound = in.limits.max_action_norm;
    for (int j = 0; bound > 0 && j < in.contact_count; ++j) {
      const double norm = action.segment(d * j, d).norm();
      if (norm > bound) action.segment(d * j, d) *= bound / norm;
    }
    Matrix J;
    in.model->jacobian(JacobianMode::Static, J);
    prediction_ = in.kappa + in.dkappa_ds * (in.model->markerMatrix() * (J * action));
    if (predict_ == Prediction::LinearOffset) prediction_.array() += predict_offset_;
    if (predict_ == Prediction::WrongSize) {
      prediction_.conservativeResize(prediction_.size() + 1);
      prediction_[prediction_.size() - 1] = 0.0;
    }
  }

  bool use_model_;
  double gain_;
  Injection inject_;
  int inject_after_;
  std::string status_prefix_, status_;
  Prediction predict_;
  double predict_offset_;
  bool metrics_, metrics_wrong_size_;
  Vector prediction_;
  std::vector<double> metrics_values_;
};

}  // namespace
}  // namespace softafford::testing_plugins

// The schema function is passed as plain `schema` on purpose: SOFTAFFORD_PLUGIN once declared
// a local of that name, so `schema` failed to compile with an obscure error. The CLI test
// `Cli.PluginsListsKindsAndRefusesBrokenOnesClearly` reads this schema back (`gain`).
using softafford::testing_plugins::schema;
SOFTAFFORD_PLUGIN(softafford::Controller, softafford::testing_plugins::GradientController,
                  "test_controller", "0.1.0", "test only: gradient descent on the loss", schema)
