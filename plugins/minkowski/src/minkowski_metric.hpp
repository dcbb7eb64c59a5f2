// The `minkowski` AffordanceMetric plugin: manipulability sets, their Minkowski aggregation
// and the task-adaptive affordance (paper Sec. III-C). Keys: docs/plugins/minkowski.md.
#pragma once

#include <memory>

#include "minkowski_evaluation.hpp"
#include "softafford/affordance_metric.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"

namespace softafford::minkowski {

std::shared_ptr<const ParameterSchema> minkowskiSchema();

/// score = Delta L_m(psi) (eq. 26), loss units, larger is better: the exact support-function
/// value (`affordance: support`) or that of the aggregated K-vertex sets (`polygon`).
/// area_metric = sum over markers of the aggregated set's area / volume (eq. 29), m^d;
/// per_contact = each contact's support-function term of Delta L_m. manipulabilitySets: the
/// K-vertex sets J_ij P_j and their Minkowski sums per marker (minkowski_sets.hpp).
class MinkowskiMetric final : public AffordanceMetric {
 public:
  MinkowskiMetric(const Value& params, const PluginContext& context);
  explicit MinkowskiMetric(const MinkowskiOptions& options) : options_(options) {}
  AffordanceScore score(const AffordanceQuery& query) const override;
  std::string unit() const override { return "loss units"; }
  std::optional<ManipulabilitySets> manipulabilitySets(const AffordanceQuery& query) const override;
  const MinkowskiOptions& options() const { return options_; }

 private:
  MinkowskiOptions options_;
};

}  // namespace softafford::minkowski
