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
/// feature targets `target` (o), from the model at its current state. With
/// affordance.candidates, scored as the ranking scores a combination: a contact that is a
/// candidate has its candidate's action set (others a ball of RunSettings::
/// affordance_radius) and the Jacobians follow affordance.jacobian and .linearization, so a
/// `contacts: auto` run at rest scores its contacts as the ranking's best. Without
/// candidates: balls of that radius and the static Jacobian with all contacts held. Needs a
/// model and a metric. Throws RuntimeFault when the Jacobian solve fails.
AffordanceOutcome scoreAffordance(Pipeline& p, const Vector& s, const Vector& target);

}  // namespace softafford::core
