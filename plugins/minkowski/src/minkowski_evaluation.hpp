// Everything the `minkowski` metric computes for one combination psi (paper Sec. III-C):
// the manipulabilities Y_ij, the aggregated manipulability sets and their size (eqs. 28, 29),
// and the task-adaptive affordance Delta L_m(psi) (eq. 26), exactly by support functions
// and from the aggregated polygons / polytopes. docs/plugins/minkowski.md has the formulas.
#pragma once

#include <limits>
#include <vector>

#include "convex_sets.hpp"
#include "softafford/affordance_metric.hpp"
#include "softafford/types.hpp"

namespace softafford::minkowski {

/// Which Delta L_m is the metric's score.
enum class AffordanceSource {
  Support,  ///< exact: sum over contacts of support functions
  Polygon,  ///< from the Minkowski sum of the K-vertex approximations (the paper's way)
};

struct MinkowskiOptions {
  int vertices = 32;  ///< K: vertices of each action set's polygon / polytope approximation
  AffordanceSource affordance = AffordanceSource::Support;
  bool area_metric = true;                     ///< compute the area metric (eq. 29)
  PolygonSum polygon_sum = PolygonSum::Merge;  ///< how 2D polygons are added
};

inline constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();

struct MinkowskiEvaluation {
  /// Delta L_m(psi) exact (loss units: those of (kappa - kappa*)^T Q (kappa - kappa*)).
  double support = 0.0;
  /// Contact j's term h_{G_j}(J_j^T dkappa/ds^T g), g = -2 Q (kappa - kappa*); sums to support.
  std::vector<double> per_contact;
  /// Delta L_m from the aggregated K-vertex sets: with o <= 3 feature components, of the
  /// Minkowski sum in feature space (<= support); with o > 3, the paper's per-marker
  /// projection sum_i max_{v in H(s_i, psi)} (dkappa/ds_i^T g) . v (>= the polygon value of
  /// Delta L_m: the markers' maxima need not share one action). NaN unless requested.
  double polygon = kNotComputed;
  /// d = 2: the K-gon discretisation bound sum_j |c_j| eps_j (action_set_support.hpp,
  /// supportGapBound2): polygon >= support - bound; with o <= 3 (or one marker) also
  /// polygon <= support. NaN for d = 3 or without the polygon.
  double polygon_gap_bound = kNotComputed;
  /// Sum over markers of marker_areas (m^d). NaN unless requested.
  double area_metric = kNotComputed;
  /// Per marker i: area (d = 2, m^2) / volume (d = 3, m^3) of ⊕_j J_ij P_j, P_j the K-vertex
  /// approximation of G_j.
  std::vector<double> marker_areas;
  /// Y_ij (e x l), eq. 22.
  Matrix manipulability;
};

/// Checks the query's sizes (as evaluate()); returns the number of markers e.
int checkedMarkerCount(const AffordanceQuery& query);

/// Evaluates `query`. `with_polygon`: also Delta L_m from the aggregated sets (always when
/// options.affordance is Polygon). Throws RuntimeFault when the query's sizes do not fit
/// (d not 2 or 3, Jacobians not (d*e) x d, dkappa/ds not o x (d*e), kappa / kappa* / weights
/// not o, action sets not one per contact, a half-space normal not of size d).
MinkowskiEvaluation evaluate(const AffordanceQuery& query, const MinkowskiOptions& options,
                             bool with_polygon = false);

}  // namespace softafford::minkowski
