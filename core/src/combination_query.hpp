// The affordance metric's query (AffordanceQuery) for one combination of contact nodes, from
// the model at its current state: used to score a run's contacts (affordance_scoring.hpp)
// and to draw a ranked combination's manipulability sets (manipulability_sets_output.hpp)
// with the same Jacobians and action sets as the ranking (affordance_ranking.hpp).
#pragma once

#include <vector>

#include "affordance_ranking.hpp"

namespace softafford::core {

struct Pipeline;

/// How the contacts' marker Jacobian blocks are formed (candidate_jacobians.hpp).
struct JacobianChoice {
  CombinedJacobian combined = CombinedJacobian::Exact;
  JacobianMode linearization = JacobianMode::Static;
  bool use_greens_functions = true;
};

/// The plan's choice (its jacobian, linearization and route).
JacobianChoice jacobianChoice(const AffordancePlan& plan);

/// The query of `nodes` (model nodes, l) with `sets` (one per node) at the markers `s`
/// (d*e, m) against the feature targets `target` (o): marker Jacobian blocks (d*e) x d per
/// `choice`, dkappa/ds, kappa, weights from the pipeline's features. The model's contacts are
/// restored to the pipeline's (when it has any). Throws RuntimeFault when a solve fails.
AffordanceQuery combinationQuery(Pipeline& p, const NodeList& nodes, std::vector<ActionSet> sets,
                                 const JacobianChoice& choice, const Vector& s,
                                 const Vector& target);

/// The index of `node` among the plan's candidates, or -1.
int candidateIndex(const AffordancePlan& plan, int node);

}  // namespace softafford::core
