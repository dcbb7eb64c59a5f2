// The manipulability sets of one contact combination psi (paper eqs. 23, 28, Fig. 7), as an
// AffordanceMetric reports them for figures (AffordanceMetric::manipulabilitySets).
#pragma once

#include <vector>

#include "softafford/types.hpp"

namespace softafford {

/// One marker i's sets, in its displacement space (d, m), origin = no displacement.
/// Vertex lists: d = 2 a convex polygon counter-clockwise; d = 3 a polytope's vertices in no
/// order. A degenerate set (a rank-deficient J_ij) keeps its extreme points.
struct MarkerManipulabilitySets {
  /// Per contact j of psi: the vertices of H_ij = J_ij P_j, P_j the metric's convex
  /// approximation of contact j's action set G_j (eq. 23).
  std::vector<std::vector<Vector>> contact_sets;
  /// Their areas (d = 2, m^2) / volumes (d = 3, m^3).
  std::vector<double> contact_measures;
  /// The vertices of the aggregated set H_i(psi) = ⊕_j J_ij P_j (eq. 28), and its measure.
  std::vector<Vector> sum;
  double sum_measure = 0.0;
  /// w_i = (dkappa/ds_i)^T g with g = -2 Q (kappa - kappa*) (loss units per m, d): the
  /// marker's direction of fastest first-order loss decrease; zero at the target.
  Vector direction;
  /// max over H_i(psi) of w_i / |w_i| . v (m): how far the aggregated set reaches in that
  /// direction (0 when w_i = 0).
  double reach = 0.0;
};

struct ManipulabilitySets {
  int dimension = 2;
  /// Per contact j: the vertices of P_j in the world frame (d, m), the approximation mapped.
  std::vector<std::vector<Vector>> action_sets;
  std::vector<MarkerManipulabilitySets> markers;  ///< one per marker, in marker order
};

}  // namespace softafford
