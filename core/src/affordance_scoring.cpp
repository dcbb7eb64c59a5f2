#include "affordance_scoring.hpp"

namespace softafford::core {

AffordanceOutcome scoreAffordance(Pipeline& p, const Vector& s, const Vector& target) {
  const int d = p.dimension, l = p.contactCount();
  Matrix J;
  const SolveReport report = p.model->jacobian(JacobianMode::Static, J);
  if (!report.converged) throw RuntimeFault("affordance: Jacobian solve failed: " + report.message);
  const Matrix marker_jacobian = p.model->markerMatrix() * J;
  AffordanceQuery query;
  query.dimension = d;
  query.contact_nodes = p.contact_nodes;
  for (int j = 0; j < l; ++j) {
    query.marker_jacobians.push_back(marker_jacobian.middleCols(d * j, d));
    ActionSet ball;
    ball.radius = p.run.affordance_radius;
    query.action_sets.push_back(ball);
  }
  query.dkappa_ds = p.features.jacobian(s);
  query.kappa = p.features.value(s);
  query.kappa_target = target;
  query.weights = p.features.weights();
  const AffordanceScore score = p.affordance->score(query);
  return {score.score, p.affordance->unit(), score.detail};
}

}  // namespace softafford::core
