#include "affordance_scoring.hpp"

#include "combination_query.hpp"

namespace softafford::core {

AffordanceOutcome scoreAffordance(Pipeline& p, const Vector& s, const Vector& target) {
  const AffordancePlan* plan = p.affordance_plan ? &*p.affordance_plan : nullptr;
  std::vector<ActionSet> sets;
  for (int node : p.contact_nodes) {
    const int k = plan ? candidateIndex(*plan, node) : -1;
    if (k >= 0) {
      sets.push_back(plan->candidates[k].action_set);
    } else {
      ActionSet ball;
      ball.radius = p.run.affordance_radius;
      sets.push_back(ball);
    }
  }
  // Without candidates: all contacts held, the model's static Jacobian (one direct solve).
  const JacobianChoice choice =
      plan ? jacobianChoice(*plan)
           : JacobianChoice{CombinedJacobian::Exact, JacobianMode::Static, false};
  const AffordanceQuery query =
      combinationQuery(p, p.contact_nodes, std::move(sets), choice, s, target);
  const AffordanceScore score = p.affordance->score(query);
  return {score.score, p.affordance->unit(), score.detail};
}

}  // namespace softafford::core
