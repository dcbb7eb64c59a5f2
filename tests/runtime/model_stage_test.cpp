// The model stage: each applied action steps the model; steps at the configured fixed
// iteration budget and unconverged steps are counted apart, the first unconverged one logged.
#include "model_stage.hpp"

#include <gtest/gtest.h>

#include <deque>

#include "state_holding_model.hpp"

namespace softafford::core {
namespace {

/// Returns the scripted reports from step() in turn; records the actions.
class ScriptedModel final : public test_support::StateHoldingModel {
 public:
  ScriptedModel() : StateHoldingModel(line(), {0}, 0.01) {}
  SolveReport step(const Vector& action) override {
    actions.push_back(action);
    SolveReport report = reports.front();
    reports.pop_front();
    return report;
  }
  SolveReport solveStatic(const Vector&) override { return {}; }
  SolveReport jacobian(JacobianMode, Matrix&) override { return {}; }
  SolveReport vectorJacobianProduct(JacobianMode, const Vector&, Vector&) override { return {}; }
  void strain(StrainMeasure, Vector& per_element, SparseMatrix*) const override {
    per_element.resize(0);
  }
  double totalStrainEnergy() const override { return 0.0; }
  std::deque<SolveReport> reports;
  std::vector<Vector> actions;

 private:
  static Mesh line() {
    Mesh mesh;
    mesh.dimension = 2;
    mesh.rest = Vector::Zero(4);
    mesh.rest[2] = 1.0;
    return mesh;
  }
};

class RecordingLogger final : public Logger {
 public:
  void log(LogLevel level, const std::string& source, const std::string& message) override {
    lines.push_back({level, source + ": " + message});
  }
  std::vector<std::pair<LogLevel, std::string>> lines;
};

SolveReport report(bool converged, bool fixed_budget, std::string message = {}) {
  SolveReport r;
  r.converged = converged;
  r.fixed_budget = fixed_budget;
  r.method = "pd-local-global";
  r.message = std::move(message);
  return r;
}

TEST(ModelStage, CountsFixedBudgetStepsApartFromUnconvergedOnesAndWarnsOnce) {
  ScriptedModel model;
  model.reports = {report(true, false),           report(false, true),
                   report(false, true),           report(false, false, "residual 3e-5 m"),
                   report(false, false, "again"), report(false, true)};
  RecordingLogger logger;
  ModelStage stage(&model, logger);
  Vector action(2);
  action << 1e-4, -2e-4;
  for (int step = 0; step < 6; ++step) stage.step(action, step);
  ASSERT_EQ(model.actions.size(), 6u);
  EXPECT_EQ(model.actions[5], action);
  EXPECT_EQ(stage.fixedBudgetSteps(), 3);  // steps 1, 2, 5: the budget, not a failure
  EXPECT_EQ(stage.unconvergedSteps(), 2);  // steps 3, 4
  ASSERT_EQ(logger.lines.size(), 1u);      // only the first unconverged step is logged
  EXPECT_EQ(logger.lines[0].first, LogLevel::Warning);
  EXPECT_EQ(logger.lines[0].second,
            "model: step 3 did not reach its tolerance (pd-local-global): residual 3e-5 m "
            "(further ones are counted in summary.json: unconverged_model_steps)");
}

TEST(ModelStage, WithoutAModelNothingIsStepped) {
  RecordingLogger logger;
  ModelStage stage(nullptr, logger);
  stage.step(Vector::Zero(2), 0);
  EXPECT_EQ(stage.fixedBudgetSteps() + stage.unconvergedSteps(), 0);
  EXPECT_TRUE(logger.lines.empty());
}

}  // namespace
}  // namespace softafford::core
