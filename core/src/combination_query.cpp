#include "combination_query.hpp"

#include <numeric>

#include "candidate_jacobians.hpp"
#include "pipeline.hpp"

namespace softafford::core {

JacobianChoice jacobianChoice(const AffordancePlan& plan) {
  return {plan.jacobian, plan.linearization, plan.use_greens_functions};
}

AffordanceQuery combinationQuery(Pipeline& p, const NodeList& nodes, std::vector<ActionSet> sets,
                                 const JacobianChoice& choice, const Vector& s,
                                 const Vector& target) {
  AffordanceQuery query;
  query.dimension = p.dimension;
  query.contact_nodes = nodes;
  query.action_sets = std::move(sets);
  {
    CandidateJacobians jacobians(*p.model, nodes, choice.linearization,
                                 choice.use_greens_functions);
    std::vector<int> all(nodes.size());
    std::iota(all.begin(), all.end(), 0);
    if (choice.combined == CombinedJacobian::Exact) {
      query.marker_jacobians = jacobians.held(all);
    } else {
      for (int k : all) query.marker_jacobians.push_back(jacobians.single(k));
    }
  }
  if (!p.contact_nodes.empty()) p.model->setContacts(p.contact_nodes);
  query.dkappa_ds = p.features.jacobian(s);
  query.kappa = p.features.value(s);
  query.kappa_target = target;
  query.weights = p.features.weights();
  return query;
}

int candidateIndex(const AffordancePlan& plan, int node) {
  for (std::size_t k = 0; k < plan.candidates.size(); ++k)
    if (plan.candidates[k].node == node) return static_cast<int>(k);
  return -1;
}

}  // namespace softafford::core
