// Test-only AffordanceMetric: the first-order loss decrease of the best action on a ball,
// sum_j radius * || (Q (k - k*))^T dk/ds J_j ||, an upper bound on eq. 26 without half-spaces.
#include "softafford/plugin.hpp"

namespace softafford::testing_plugins {
namespace {

std::shared_ptr<const ParameterSchema> schema() {
  return std::make_shared<ParameterSchema>();
}

class BallAffordance final : public AffordanceMetric {
 public:
  BallAffordance(const Value&, const PluginContext&) {}
  AffordanceScore score(const AffordanceQuery& q) const override {
    const Vector g = q.dkappa_ds.transpose() * q.weights.cwiseProduct(q.kappa - q.kappa_target);
    double total = 0.0;
    for (std::size_t j = 0; j < q.marker_jacobians.size(); ++j)
      total += q.action_sets[j].radius * (q.marker_jacobians[j].transpose() * g).norm();
    AffordanceScore score;
    score.score = total;
    score.detail = "ball bound";
    return score;
  }
  std::string unit() const override { return "loss"; }
};

}  // namespace
}  // namespace softafford::testing_plugins

SOFTAFFORD_PLUGIN(softafford::AffordanceMetric, softafford::testing_plugins::BallAffordance,
                  "test_affordance", "0.1.0", "test only: first-order loss decrease on a ball",
                  softafford::testing_plugins::schema)
