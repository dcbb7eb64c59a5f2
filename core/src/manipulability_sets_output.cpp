#include "manipulability_sets_output.hpp"

#include <filesystem>
#include <fstream>

#include "combination_query.hpp"
#include "json_writer.hpp"
#include "pipeline.hpp"

namespace softafford::core {
namespace {

void writeVector(JsonWriter& json, const Vector& v) {
  json.beginArray();
  for (Index k = 0; k < v.size(); ++k) json.value(v(k));
  json.endArray();
}

void writeVertices(JsonWriter& json, const std::vector<Vector>& vertices) {
  json.beginArray();
  for (const Vector& v : vertices) writeVector(json, v);
  json.endArray();
}

int rankOf(const AffordanceRanking& ranking, const NodeList& nodes) {
  for (std::size_t r = 0; r < ranking.ranked.size(); ++r)
    if (ranking.ranked[r].nodes == nodes) return static_cast<int>(r) + 1;
  return 0;
}

void writeCombination(JsonWriter& json, const SetsRequest& request, int rank,
                      const AffordanceScore& score, const ManipulabilitySets& sets) {
  json.beginObject();
  json.field("label", request.label).field("rank", rank);
  json.key("contacts").beginArray();
  for (int node : request.nodes) json.value(node);
  json.endArray();
  json.field("affordance", score.score).field("area_metric", score.area_metric);
  json.key("action_sets").beginArray();
  for (const auto& set : sets.action_sets) writeVertices(json, set);
  json.endArray();
  json.key("markers").beginArray();
  for (std::size_t i = 0; i < sets.markers.size(); ++i) {
    const MarkerManipulabilitySets& m = sets.markers[i];
    json.beginObject().field("marker", static_cast<int>(i));
    json.key("contact_sets").beginArray();
    for (const auto& set : m.contact_sets) writeVertices(json, set);
    json.endArray();
    json.key("contact_areas").beginArray();
    for (double a : m.contact_measures) json.value(a);
    json.endArray();
    json.key("sum");
    writeVertices(json, m.sum);
    json.field("sum_area", m.sum_measure);
    json.key("direction");
    writeVector(json, m.direction);
    json.field("reach", m.reach);
    json.endObject();
  }
  json.endArray();
  json.endObject();
}

}  // namespace

bool writeManipulabilitySets(Pipeline& p, const AffordancePlan& plan,
                             const AffordanceRanking& ranking,
                             const std::vector<SetsRequest>& requests, const std::string& dir) {
  namespace fs = std::filesystem;
  const Vector s0 = p.marker_rest;
  const Vector target = p.features.target(s0);
  JsonWriter json;
  json.beginObject();
  json.field("name", p.name).field("dimension", p.dimension).field("unit", ranking.unit);
  json.field("jacobian",
             std::string(plan.jacobian == CombinedJacobian::Exact ? "exact" : "superposition"));
  json.key("combinations").beginArray();
  for (const SetsRequest& request : requests) {
    std::vector<ActionSet> action_sets;
    for (int node : request.nodes) {
      const int k = candidateIndex(plan, node);
      if (k < 0)
        throw RuntimeFault("manipulability sets: node " + std::to_string(node) +
                           " is no affordance candidate");
      action_sets.push_back(plan.candidates[k].action_set);
    }
    const AffordanceQuery query = combinationQuery(p, request.nodes, std::move(action_sets),
                                                   jacobianChoice(plan), s0, target);
    const std::optional<ManipulabilitySets> sets = p.affordance->manipulabilitySets(query);
    if (!sets) return false;
    writeCombination(json, request, rankOf(ranking, request.nodes), p.affordance->score(query),
                     *sets);
  }
  json.endArray();
  json.endObject();
  const fs::path path = fs::path(dir) / "manipulability_sets.json";
  std::ofstream out(path);
  out << json.str() << "\n";
  if (!out) throw RuntimeFault("cannot write " + path.string());
  return true;
}

}  // namespace softafford::core
