// The affordance ranking (paper eqs. 18-27, Sec. IV-C4): every combination psi of l
// candidate contacts at least `min_distance` apart, scored by the pipeline's affordance metric
// at the model's current state and the markers' rest positions, best first.
//
// The `affordance:` keys it reads (pipeline_schema.cpp documents them):
//   candidates: [...]           affordance_candidates.hpp
//   contacts_per_combination: l (default: the number of `contacts:`; required with auto)
//   min_distance: 0.02          m between any two contacts of a combination (0: no filter)
//   jacobian: superposition     | exact (candidate_jacobians.hpp)
//   linearization: static       | step (the model's JacobianMode)
//   max_combinations: 100000    bound on the work, checked before it
#pragma once

#include <string>
#include <vector>

#include "affordance_candidates.hpp"
#include "softafford/affordance_metric.hpp"

namespace softafford::core {

struct Pipeline;

enum class CombinedJacobian { Superposition, Exact };

struct AffordancePlan {
  std::vector<Candidate> candidates;
  int contacts_per_combination = 1;
  double min_distance = 0.0;  ///< m
  CombinedJacobian jacobian = CombinedJacobian::Superposition;
  JacobianMode linearization = JacobianMode::Static;
  bool use_greens_functions = true;  ///< false: one model solve per combination (tests)
};

/// The plan of a validated `affordance:` section with `candidates`, for `model`; `radius` is
/// the action sets' outward radius (m), `default_l` the contacts per combination when the
/// section does not say. Throws ConfigError at the offending key (too few candidates for l,
/// more combinations than max_combinations, ...).
AffordancePlan readAffordancePlan(const DeformationModel& model, const Value& section,
                                  double radius, int default_l);

/// Every l-subset of the candidates (indices, ascending, lexicographic order) whose contacts
/// are pairwise at least min_distance apart (rest positions); `filtered_out` counts the others.
std::vector<std::vector<int>> contactCombinations(const std::vector<Candidate>& candidates, int l,
                                                  double min_distance, long long* filtered_out);
/// C(n, l), saturating at 2^62.
long long binomial(int n, int l);

struct RankedCombination {
  std::vector<int> candidates;  ///< indices into the plan's candidates
  NodeList nodes;               ///< their model nodes
  AffordanceScore score;
};

struct AffordanceRanking {
  std::vector<RankedCombination> ranked;  ///< by score, best first (ties: combination order)
  std::string unit;                       ///< the metric's
  int candidates = 0;
  long long filtered_out = 0;  ///< combinations closer than min_distance
  bool greens_functions = false;
  int model_solves = 0;
  double jacobian_ms = 0.0, scoring_ms = 0.0;
};

/// Ranks the plan's combinations with the pipeline's metric and features at the markers'
/// rest positions (targets from them). The model's contacts are restored to the pipeline's
/// (when it has any). Throws RuntimeFault (a failed solve, a metric that cannot score).
AffordanceRanking rankCombinations(Pipeline& p, const AffordancePlan& plan);

/// DIR/ranking.csv (rank, contacts, affordance, area_metric, per_contact) and
/// DIR/summary.json (best combination, numbers, times).
void writeRanking(const Pipeline& p, const AffordancePlan& plan, const AffordanceRanking& ranking,
                  const std::string& dir);

}  // namespace softafford::core
