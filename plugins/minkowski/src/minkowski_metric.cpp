#include "minkowski_metric.hpp"

#include <cstdio>
#include <stdexcept>

#include "minkowski_sets.hpp"
#include "softafford/choice_table.hpp"
#include "softafford/config_error.hpp"

namespace softafford::minkowski {
namespace {

constexpr auto kAffordanceSources = choiceTable<AffordanceSource>(
    {{"support", AffordanceSource::Support}, {"polygon", AffordanceSource::Polygon}});

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

constexpr auto kPolygonSums =
    choiceTable<PolygonSum>({{"merge", PolygonSum::Merge}, {"cgal", PolygonSum::Cgal}});

}  // namespace

std::shared_ptr<const ParameterSchema> minkowskiSchema() {
  auto schema = std::make_shared<ParameterSchema>();
  schema->integer("vertices")
      .defaultValue(32)
      .min(4)
      .max(256)
      .doc(
          "K: vertices of each action set's convex polygon (d = 2) / polytope (d = 3) "
          "approximation, the hull of its support points in K directions (2D: equally spaced; "
          "3D: a Fibonacci lattice); used by the area metric and by `affordance: polygon`");
  schema->choice("affordance", kAffordanceSources, AffordanceSource::Support)
      .doc(
          "which Delta L_m (eq. 26) is the score: support = exact, the sum over contacts of "
          "support functions; polygon = from the Minkowski sum of the K-vertex sets (feature "
          "space for o <= 3 components, per marker above)");
  schema->boolean("area_metric")
      .defaultValue(true)
      .doc(
          "also compute the area metric (eq. 29): the sum over markers of the area (2D, m^2) / "
          "volume (3D, m^3) of the Minkowski sum of J_ij G_j; false leaves it NaN and skips CGAL");
  schema->choice("minkowski_sum", kPolygonSums, PolygonSum::Merge)
      .doc(
          "how two convex polygons (d = 2) are added: merge = their edges merged by angle, "
          "O(K) per sum; cgal = CGAL::minkowski_sum_2 with an exact kernel (the same "
          "polygon, about 20 times slower). 3D polytopes: always CGAL::convex_hull_3 of the "
          "vertex sums");
  return schema;
}

MinkowskiMetric::MinkowskiMetric(const Value& params, const PluginContext&) {
  options_.vertices = static_cast<int>(params.getInt("vertices"));
  options_.affordance = kAffordanceSources.read(params, "affordance", "minkowski");
  options_.area_metric = params.getBool("area_metric");
  options_.polygon_sum = kPolygonSums.read(params, "minkowski_sum", "minkowski");
}

AffordanceScore MinkowskiMetric::score(const AffordanceQuery& query) const {
  MinkowskiEvaluation result;
  try {
    result = evaluate(query, options_);
  } catch (const std::invalid_argument& e) {
    throw RuntimeFault(std::string("minkowski: ") + e.what());
  }
  AffordanceScore score;
  score.score = options_.affordance == AffordanceSource::Support ? result.support : result.polygon;
  score.area_metric = result.area_metric;
  score.per_contact = result.per_contact;
  score.detail = "support=" + number(result.support);
  if (options_.affordance == AffordanceSource::Polygon)
    score.detail +=
        ", polygon=" + number(result.polygon) + ", gap_bound=" + number(result.polygon_gap_bound);
  score.detail += ", area=" + number(result.area_metric) +
                  ", Y_min=" + number(result.manipulability.minCoeff()) +
                  ", Y_max=" + number(result.manipulability.maxCoeff()) +
                  ", K=" + std::to_string(options_.vertices);
  return score;
}

std::optional<ManipulabilitySets> MinkowskiMetric::manipulabilitySets(
    const AffordanceQuery& query) const {
  try {
    return minkowski::manipulabilitySets(query, options_);
  } catch (const std::invalid_argument& e) {
    throw RuntimeFault(std::string("minkowski: ") + e.what());
  }
}

}  // namespace softafford::minkowski
