// AffordanceMetric: scores a contact combination before acting (paper Sec. III-C).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "softafford/action_set.hpp"
#include "softafford/manipulability_sets.hpp"
#include "softafford/types.hpp"

namespace softafford {

/// What a metric sees of one candidate combination psi = {contact_1..contact_l}.
/// Sizes: d dimension, e markers, l contacts, o feature components.
struct AffordanceQuery {
  int dimension = 2;
  std::vector<int> contact_nodes;        ///< model node of each contact (for reports)
  std::vector<Matrix> marker_jacobians;  ///< per contact j: d s / d u_j, (d*e) x d
  std::vector<ActionSet> action_sets;    ///< per contact
  Matrix dkappa_ds;                      ///< o x (d*e)
  Vector kappa;                          ///< current features (o)
  Vector kappa_target;                   ///< kappa* (o)
  Vector weights;                        ///< diagonal of Q (o)
};

struct AffordanceScore {
  double score = 0.0;  ///< larger is better; the metric's own unit (documented by it)
  std::string detail;  ///< e.g. "area=..., vertices=..."
  /// A size of the combination's manipulability sets (paper eq. 29), larger is better: for
  /// `minkowski`, the sum over markers i of the area (d = 2, m^2) or volume (d = 3, m^3) of
  /// the Minkowski sum over contacts j of J_ij G_j in marker-displacement space. NaN when
  /// the metric has no such number.
  double area_metric = std::numeric_limits<double>::quiet_NaN();
  /// Each contact's term of `score`, in the order of AffordanceQuery::contact_nodes, in the
  /// unit of score (for `minkowski`: contact j's support-function term of Delta L_m, so the
  /// terms sum to score when score is the support-function value). Empty when the metric
  /// does not split its score by contact.
  std::vector<double> per_contact;
};

class AffordanceMetric {
 public:
  virtual ~AffordanceMetric() = default;
  /// Scores one combination. Throws RuntimeFault on a degenerate query it cannot score.
  virtual AffordanceScore score(const AffordanceQuery& query) const = 0;
  /// The unit of score() for reports, e.g. "m^2" or "loss units".
  virtual std::string unit() const = 0;
  /// The manipulability sets of one combination, for figures (`softafford affordance` writes
  /// the best combination's to manipulability_sets.json). Optional: a metric without such
  /// sets returns none (the default). Throws RuntimeFault as score() does.
  virtual std::optional<ManipulabilitySets> manipulabilitySets(const AffordanceQuery&) const {
    return std::nullopt;
  }
};

}  // namespace softafford
