#include "affordance_ranking.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "candidate_jacobians.hpp"
#include "json_writer.hpp"
#include "pipeline.hpp"
#include "softafford/choice_table.hpp"
#include "softafford/interrupt.hpp"

namespace softafford::core {
namespace {

constexpr const char* kWho = "pipeline";
constexpr auto kCombined = choiceTable<CombinedJacobian>(
    {{"superposition", CombinedJacobian::Superposition}, {"exact", CombinedJacobian::Exact}});
constexpr auto kLinearizations =
    choiceTable<JacobianMode>({{"static", JacobianMode::Static}, {"step", JacobianMode::Step}});

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string joined(const std::vector<double>& xs) {
  std::ostringstream out;
  out.precision(10);
  for (std::size_t k = 0; k < xs.size(); ++k) out << (k ? " " : "") << xs[k];
  return out.str();
}

std::string joinedNodes(const NodeList& nodes) {
  std::string out;
  for (std::size_t k = 0; k < nodes.size(); ++k) out += (k ? " " : "") + std::to_string(nodes[k]);
  return out;
}

}  // namespace

long long binomial(int n, int l) {
  if (l < 0 || l > n) return 0;
  long double c = 1;
  for (int k = 1; k <= l; ++k) c = c * (n - l + k) / k;
  return c > 4.6e18L ? (1LL << 62) : static_cast<long long>(std::llround(c));
}

AffordancePlan readAffordancePlan(const DeformationModel& model, const Value& section,
                                  double radius, int default_l) {
  AffordancePlan plan;
  plan.candidates = resolveCandidates(model, section.at("candidates"), radius);
  plan.jacobian = kCombined.read(section, "jacobian", kWho);
  plan.linearization = kLinearizations.read(section, "linearization", kWho);
  plan.min_distance = section.getReal("min_distance");
  const int n = static_cast<int>(plan.candidates.size());
  if (section.has("contacts_per_combination")) {
    plan.contacts_per_combination = static_cast<int>(section.getInt("contacts_per_combination"));
    if (plan.contacts_per_combination > n)
      throw section.errorAt("contacts_per_combination",
                            "expected at most the number of candidates (" + std::to_string(n) + ")",
                            kWho);
  } else {
    plan.contacts_per_combination = default_l;
    if (default_l > n)
      throw section.errorAt("candidates",
                            "expected at least as many candidates as contacts (" +
                                std::to_string(default_l) + "), got " + std::to_string(n),
                            kWho);
  }
  const long long count = binomial(n, plan.contacts_per_combination);
  const long long limit = section.getInt("max_combinations");
  if (count > limit)
    throw section.errorAt("max_combinations",
                          std::to_string(count) + " combinations of " +
                              std::to_string(plan.contacts_per_combination) + " of " +
                              std::to_string(n) + " candidates exceed this bound (" +
                              std::to_string(limit) + "): raise it or give fewer candidates",
                          kWho);
  return plan;
}

std::vector<std::vector<int>> contactCombinations(const std::vector<Candidate>& candidates, int l,
                                                  double min_distance, long long* filtered_out) {
  const int n = static_cast<int>(candidates.size());
  std::vector<std::vector<int>> out;
  long long skipped = 0;
  if (l < 1 || l > n) return out;
  // too_close[a][b]: the pair violates the distance filter.
  std::vector<std::vector<char>> too_close(n, std::vector<char>(n, 0));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      too_close[a][b] =
          (candidates[a].position - candidates[b].position).norm() < min_distance * (1 - 1e-12);
  std::vector<int> pick(l);
  for (int k = 0; k < l; ++k) pick[k] = k;
  while (true) {
    bool ok = true;
    for (int a = 0; a < l && ok; ++a)
      for (int b = a + 1; b < l && ok; ++b) ok = !too_close[pick[a]][pick[b]];
    if (ok) {
      out.push_back(pick);
    } else {
      ++skipped;
    }
    int k = l - 1;
    while (k >= 0 && pick[k] == n - l + k) --k;
    if (k < 0) break;
    ++pick[k];
    for (int j = k + 1; j < l; ++j) pick[j] = pick[j - 1] + 1;
  }
  if (filtered_out) *filtered_out = skipped;
  return out;
}

AffordanceRanking rankCombinations(Pipeline& p, const AffordancePlan& plan) {
  using Clock = std::chrono::steady_clock;
  AffordanceRanking ranking;
  ranking.unit = p.affordance->unit();
  ranking.candidates = static_cast<int>(plan.candidates.size());
  const std::vector<std::vector<int>> combinations = contactCombinations(
      plan.candidates, plan.contacts_per_combination, plan.min_distance, &ranking.filtered_out);

  const Vector s0 = p.marker_rest;
  const Vector target = p.features.target(s0);
  AffordanceQuery query;
  query.dimension = p.dimension;
  query.dkappa_ds = p.features.jacobian(s0);
  query.kappa = p.features.value(s0);
  query.kappa_target = target;
  query.weights = p.features.weights();

  NodeList nodes;
  for (const Candidate& c : plan.candidates) nodes.push_back(c.node);
  auto t0 = Clock::now();
  CandidateJacobians jacobians(*p.model, nodes, plan.linearization, plan.use_greens_functions);
  const bool exact = plan.jacobian == CombinedJacobian::Exact;
  if (!exact)
    for (int k = 0; k < ranking.candidates; ++k) jacobians.single(k);
  double jacobian_ms = msSince(t0), scoring_ms = 0.0;

  for (const std::vector<int>& combination : combinations) {
    throwIfInterrupted("affordance ranking");
    t0 = Clock::now();
    query.contact_nodes.clear();
    query.action_sets.clear();
    query.marker_jacobians.clear();
    if (exact) {
      query.marker_jacobians = jacobians.held(combination);
    } else {
      for (int k : combination) query.marker_jacobians.push_back(jacobians.single(k));
    }
    const auto t1 = Clock::now();
    jacobian_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    for (int k : combination) {
      query.contact_nodes.push_back(plan.candidates[k].node);
      query.action_sets.push_back(plan.candidates[k].action_set);
    }
    RankedCombination r;
    r.candidates = combination;
    r.nodes = query.contact_nodes;
    r.score = p.affordance->score(query);
    scoring_ms += msSince(t1);
    ranking.ranked.push_back(std::move(r));
  }
  std::stable_sort(ranking.ranked.begin(), ranking.ranked.end(),
                   [](const RankedCombination& a, const RankedCombination& b) {
                     return a.score.score > b.score.score;
                   });
  ranking.greens_functions = jacobians.usesGreensFunctions();
  ranking.model_solves = jacobians.modelSolves();
  ranking.jacobian_ms = jacobian_ms;
  ranking.scoring_ms = scoring_ms;
  if (!p.contact_nodes.empty()) p.model->setContacts(p.contact_nodes);
  return ranking;
}

void writeRanking(const Pipeline& p, const AffordancePlan& plan, const AffordanceRanking& ranking,
                  const std::string& dir) {
  namespace fs = std::filesystem;
  std::ofstream csv(fs::path(dir) / "ranking.csv");
  csv.precision(10);
  csv << "rank,contacts,affordance,area_metric,per_contact\n";
  for (std::size_t r = 0; r < ranking.ranked.size(); ++r) {
    const RankedCombination& c = ranking.ranked[r];
    csv << r + 1 << "," << joinedNodes(c.nodes) << "," << c.score.score << ",";
    if (std::isfinite(c.score.area_metric)) csv << c.score.area_metric;
    csv << "," << joined(c.score.per_contact) << "\n";
  }
  if (!csv) throw RuntimeFault("cannot write " + (fs::path(dir) / "ranking.csv").string());

  JsonWriter json;
  json.beginObject();
  json.field("name", p.name);
  json.key("best").beginObject();
  if (!ranking.ranked.empty()) {
    const RankedCombination& best = ranking.ranked.front();
    json.key("contacts").beginArray();
    for (int node : best.nodes) json.value(node);
    json.endArray();
    json.field("affordance", best.score.score).field("area_metric", best.score.area_metric);
    json.field("detail", best.score.detail);
  }
  json.endObject();
  json.field("unit", ranking.unit);
  json.field("candidates", ranking.candidates);
  json.field("contacts_per_combination", plan.contacts_per_combination);
  json.field("min_distance_m", plan.min_distance);
  json.field("scored", static_cast<long long>(ranking.ranked.size()));
  json.field("filtered_out", ranking.filtered_out);
  json.field("jacobian", std::string(kCombined.name(plan.jacobian)));
  json.field("linearization", std::string(kLinearizations.name(plan.linearization)));
  json.field("greens_functions", ranking.greens_functions);
  json.field("model_solves", ranking.model_solves);
  json.field("jacobian_ms", ranking.jacobian_ms).field("scoring_ms", ranking.scoring_ms);
  json.field("time_ms", ranking.jacobian_ms + ranking.scoring_ms);
  json.endObject();
  std::ofstream out(fs::path(dir) / "summary.json");
  out << json.str() << "\n";
  if (!out) throw RuntimeFault("cannot write " + (fs::path(dir) / "summary.json").string());
}

}  // namespace softafford::core
