// Projective Dynamics constraints: groups of elements sharing one shape and one projection.
//
// Each constraint i acts on NN nodes through a linear map F_i = X_e^T G_i (d x K), where X_e
// (NN x d) stacks the element's node positions and G_i (NN x K) is fixed at rest. Its energy
// is w_i/2 ||F_i - P(F_i)||_F^2, P the closest point of a constraint manifold:
//   Rotation: the closest rotation (K = d) or orthonormal 3x2 frame (surfaces): corotational
//             strain (ARAP);
//   Volume:   the closest F' whose singular values' product lies in [range_min, range_max]
//             (volume for tets, area for triangles);
//   Bending:  F = e is the 3x1 cot-weighted curvature vector of a hinge; P = n0 e/|e| with the
//             rest norm n0 (P = 0 for flat rest hinges, so the energy is then quadratic).
// A Rotation group may carry a volume term on the same elements (volume_weight non-empty):
// element i then has the energy (w_i - v_i)/2 ||F - R||^2 + v_i/2 ||F - P_vol||^2, written as
// one projection (w_i - v_i) R + v_i P_vol over w_i, so F and its polar rotation are computed
// once and the element's Hessian block is scattered once.
// The PD global matrix gets w_i G_i G_i^T per constraint (the same for every coordinate).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

namespace softafford::pd {

enum class ProjectionKind { Rotation, Volume, Bending };

struct ConstraintGroup {
  ProjectionKind kind = ProjectionKind::Rotation;
  int dim = 2;                                 ///< d, coordinates per node
  int cols = 2;                                ///< K, columns of F
  int nodes_per = 3;                           ///< NN
  std::vector<int> nodes;                      ///< count * NN
  std::vector<double> G;                       ///< count * NN * K, each NN x K column-major
  std::vector<double> weight;                  ///< count, w_i (already including the rest measure)
  std::vector<double> volume_weight;           ///< Rotation groups: v_i of a fused volume term
  double range_min = 1.0, range_max = 1.0;     ///< Volume, or Rotation with volume_weight
  std::vector<double> rest_norm;               ///< Bending only: n0 per hinge
  std::vector<Eigen::Quaterniond> warm;        ///< warm starts of 3x3 polar decompositions
  std::vector<Eigen::Quaterniond> warm_eigen;  ///< Volume, tets: warm starts of V in F = U S V^T

  int count() const { return static_cast<int>(weight.size()); }
  const int* nodesOf(int i) const { return nodes.data() + static_cast<size_t>(i) * nodes_per; }
  const double* gOf(int i) const { return G.data() + static_cast<size_t>(i) * nodes_per * cols; }
  /// True when every projection is constant (flat-rest bending): the Hessian correction is 0.
  bool isQuadratic() const;
};

/// Local step: projects every constraint at positions X (n x d, column-major) and writes
/// P_i^T (K x d) into rows [row_offset + i*K, ... + K) of `Pstack`. Returns the total energy
/// sum_i w_i/2 ||F_i - P_i||^2. Runs on `threads` threads.
double projectGroup(ConstraintGroup& group, const Eigen::MatrixXd& X, Eigen::MatrixXd* Pstack,
                    int row_offset, int threads);

/// Receives one element's Hessian correction: the element index and its dense (NN*d)^2 block,
/// row-major (local dof a*d + coordinate). Called concurrently for different elements.
using CorrectionSink = std::function<void(int element, const double* block)>;

/// Hessian corrections Hvar_i = w_i K_i^T (dP/dF)(F_i) K_i, where F_i = K_i x_e, for the
/// constraints listed in `elements`, each passed to `sink` (the element Hessian is
/// w_i K^T K - Hvar_i). With threads > 1 the list is split across threads: the caller makes
/// sure no two listed elements write the same entries (e.g. by colouring).
void hessianCorrections(ConstraintGroup& group, const Eigen::MatrixXd& X,
                        const std::vector<int>& elements, int threads, const CorrectionSink& sink);

/// Partition of the group's constraints into colours, no two constraints of one colour
/// sharing a node (greedy, in index order).
std::vector<std::vector<int>> colourByNodes(const ConstraintGroup& group, int node_count);

/// dP/dF of one constraint at F (d x K, column-major data) as a (dK) x (dK) matrix, row/col
/// index r*K + c for F(r, c). Exposed for tests. `warm` is used for 3x3 rotations.
Eigen::MatrixXd projectionDerivative(const ConstraintGroup& group, int i, const Eigen::MatrixXd& F,
                                     Eigen::Quaterniond* warm);
/// P(F) of one constraint (d x K). Exposed for tests.
Eigen::MatrixXd projectOne(const ConstraintGroup& group, int i, const Eigen::MatrixXd& F,
                           Eigen::Quaterniond* warm);

}  // namespace softafford::pd
