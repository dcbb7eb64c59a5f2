// Scores the configured contacts with the pipeline's affordance metric, once, when the
// targets are latched (part of the run loop's features stage).
#pragma once

#include <string>

#include "pipeline.hpp"

namespace softafford::core {

struct AffordanceOutcome {
  double score = 0.0;
  std::string unit, detail;
};

/// The metric's score of the pipeline's contacts at the markers `s` (d*e, m) against the
/// feature targets `target` (o), from the model's static Jacobian; each contact's action set
/// is a ball of the pipeline's affordance radius (RunSettings::affordance_radius). Needs a
/// model and a metric. Throws RuntimeFault when the Jacobian solve fails.
AffordanceOutcome scoreAffordance(Pipeline& p, const Vector& s, const Vector& target);

}  // namespace softafford::core
