// What a run does besides its plugins, typed once when the pipeline is built: the run loop
// and its stages read these fields, never the YAML.
#pragma once

#include "softafford/controller.hpp"
#include "softafford/value.hpp"
#include "stop_criteria.hpp"

namespace softafford::core {

/// The pipeline's `output:` section.
struct OutputSettings {
  bool log = true;       ///< write log.csv (and controller_status.csv, see LogStage)
  int frames_every = 0;  ///< a simulated world writes VTK frames every N steps; 0: never
};

struct RunSettings {
  OutputSettings output;
  /// Targets latched from the mean of the first N new frames with every marker valid.
  int target_frames = 1;
  /// Radius of each contact's action set for the affordance metric (m): the pipeline's
  /// `affordance.action_radius`, or max_action_norm when it is not given.
  double affordance_radius = 0.0;
  StopCriteria stop;  ///< the `stop:` criteria (a fresh copy per run)
};

/// Reads the run settings from a validated pipeline root (defaults filled in). `limits` are
/// the pipeline's control limits (the default action radius). Throws ConfigError at
/// `stop.feature_error_below` if its size fits neither 1 nor `feature_size`.
RunSettings readRunSettings(const Value& root, int feature_size, const ControlLimits& limits);

}  // namespace softafford::core
