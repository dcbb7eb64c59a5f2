// The stages of one run, in the order of a control step: sense, features, control, safety,
// actuate, model, world, log (the timing columns of log.csv and summary.json).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "actuate_stage.hpp"
#include "control_stage.hpp"
#include "controller_reports.hpp"
#include "feature_stage.hpp"
#include "log_stage.hpp"
#include "model_stage.hpp"
#include "pipeline.hpp"
#include "run_loop.hpp"
#include "safety_filter.hpp"
#include "sense_stage.hpp"
#include "stage_timings.hpp"
#include "target_latch.hpp"
#include "world_stage.hpp"

namespace softafford::core {

enum Stage { kSense, kFeatures, kControl, kSafety, kActuate, kModel, kWorld, kLog, kStageCount };
/// The names of the stages, in Stage order.
const std::vector<std::string>& stageNames();

enum class StepOutcome {
  Continue,  ///< the next step follows
  Done,      ///< a stop criterion or max_steps ended the run (the result says which)
  Fault,     ///< the run must stop every actuator: faultReason() says why
};

class StageSequence {
 public:
  /// Builds every stage of `p` (opens log.csv unless output.log is false, creates the frames
  /// directory, resets the controller). Figures go to `result` as the run goes. Owns nothing.
  StageSequence(Pipeline& p, const RunOptions& options, Logger& logger, RunResult& result);
  /// Frame 0 of a simulated world: before any action.
  void writeInitialFrame() { world_.writeInitialFrame(); }
  /// Control step `step` at run time `t` (s): every stage once, each timed. Steps before the
  /// targets are latched only sense (and advance a simulated world).
  StepOutcome step(int step, double t);
  const std::string& faultReason() const { return fault_; }
  /// The run's final figures into the result (after the loop, whatever ended it).
  void finish();

 private:
  template <class F>
  decltype(auto) timed(Stage stage, F&& f);
  void latchTargets(const Vector& s0);
  StepOutcome fault(std::string why);

  Pipeline& p_;
  RunResult& result_;
  StopCriteria stop_;  // a fresh copy per run (it counts held steps)
  StageTimings timings_;
  ControlStage control_;  // before reports_ and log_: resets the controller (its metric names)
  ControllerReports reports_;
  LogStage log_;
  WorldStage world_;
  SenseStage sense_;
  TargetLatch latch_;
  FeatureStage features_;
  SafetyFilter safety_;
  ActuateStage actuate_;
  ModelStage model_;
  std::string fault_;
};

}  // namespace softafford::core
