// DIR/manipulability_sets.json: the manipulability sets of ranked combinations (paper Fig. 7),
// drawn by `softafford plot` into manipulability_sets.png.
//
//   {"name", "dimension", "unit", "jacobian",
//    "combinations": [{"label", "rank", "contacts": [nodes], "affordance", "area_metric",
//                      "action_sets": [[[x, y], ...] per contact],          (world frame, m)
//                      "markers": [{"marker", "contact_sets": [[[x, y], ...] per contact],
//                                   "contact_areas": [...], "sum": [[x, y], ...],
//                                   "sum_area", "direction": [..], "reach"}]}]}
//
// Sets in each marker's displacement space (m; areas m^2, volumes m^3 for d = 3),
// softafford/manipulability_sets.hpp; `direction` in loss units per m, `reach` in m.
#pragma once

#include <string>
#include <vector>

#include "affordance_ranking.hpp"

namespace softafford::core {

struct Pipeline;

/// One combination to draw: model nodes (each a candidate of the plan) and its label.
struct SetsRequest {
  NodeList nodes;
  std::string label;  ///< e.g. "best", "requested"
};

/// Writes DIR/manipulability_sets.json for `requests`, each at the markers' rest positions
/// (targets from them) with the plan's Jacobians and the candidates' action sets, as the
/// ranking scored it; `rank` is its 1-based place in `ranking` (0 when not ranked, e.g.
/// closer than min_distance). Returns false and writes nothing when the metric has no sets
/// (AffordanceMetric::manipulabilitySets). Throws RuntimeFault (a failed solve, an
/// unwritable file); a node that is no candidate is a RuntimeFault too (callers check).
bool writeManipulabilitySets(Pipeline& p, const AffordancePlan& plan,
                             const AffordanceRanking& ranking,
                             const std::vector<SetsRequest>& requests, const std::string& dir);

}  // namespace softafford::core
