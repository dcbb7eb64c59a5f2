// The MPC problem of paper eqs. 6-8, linearised at the current state, as plain data.
//
// Sizes: d dimension, l contacts, e markers, o features, E elements, h horizon (actions).
// Decision variables: x = [a_0; a_1; ...; a_{h-1}], h*d*l entries (m), a_i = [a_i,1; ...;
// a_i,l], one displacement per contact per step (d each), in the model's contact order.
//
// Prediction (visual feedback, Sec. III-D3): from the MEASURED markers s_0,
//   s_{i+1} = s_i + M a_i,   M = Phi J = ds/da ((d*e) x (d*l)),
// with J = dq/da the model's deformation Jacobian and Phi its marker matrix (eq. 8: the
// linearised model is held fixed over the horizon).
// Cost: C(x) = sum_{i=0}^{h-1} alpha^i L(kappa(s_{i+1})), L = 1/2 (kappa - kappa*)^T Q
// (kappa - kappa*), Q = diag(weights) (eq. 7), kappa evaluated by a FeatureFunction.
// Constraints, for every step i = 0..h-1:
//   ||a_i,c||_2 <= a_max                                   every contact c (eq. 6)
//   n^T a_i,c <= b                                         each HalfSpace of contact c
//   eps_min <= eps_0,e + S_e (a_0 + ... + a_i) <= eps_max  every element e (eq. 6)
// where eps_0 (E) is the per-element strain at the current state and S = d eps / d a
// (E x (d*l)) its Jacobian with respect to the contact motion: S = (d eps / dq) J, the
// model's strain gradient (DeformationModel::strain(measure, eps, &G)) times its deformation
// Jacobian. Strain bounds that provably cannot become active within the horizon are pruned
// (strain_rows.hpp); no other pruning.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlopt.h>

#include "softafford/types.hpp"

namespace softafford::mpc {

/// Admissible half-space of one contact's action: normal^T a <= offset (normal: d, any
/// non-zero length; offset >= 0, in m times |normal|, so that a = 0 is admissible). setup.md's
/// outward half-planes are offset = 0 with the inward normal (e.g. x <= 0 on the left edge: normal
/// (1, 0)).
struct HalfSpace {
  int contact = 0;
  Vector normal;
  double offset = 0.0;
};

/// Per-element strain, linearised in the contact motion.
struct LinearStrain {
  Vector current;    ///< eps_0, E entries (the measure's units, e.g. det F: 1)
  Matrix jacobian;   ///< S = d eps / d a, E x (d*l), per m
  double min = 0.0;  ///< eps_min
  double max = 1.4;  ///< eps_max
};

struct MpcProblem {
  int dimension = 2;             ///< d
  int contact_count = 0;         ///< l
  int horizon = 1;               ///< h, 1..10 actions
  double discount = 1.0;         ///< alpha in (0, 1]
  double max_action_norm = 0.0;  ///< a_max, m per contact per step (> 0)
  Vector markers;                ///< measured s_0 (d*e, m)
  Matrix marker_jacobian;        ///< M = Phi J, (d*e) x (d*l)
  Vector kappa_target;           ///< kappa* (o)
  Vector weights;                ///< diagonal of Q (o), >= 0
  std::vector<HalfSpace> half_spaces;
  std::optional<LinearStrain> strain;
  /// Starting point (h*d*l, m), e.g. shiftedWarmStart() of the previous solution; zero if
  /// empty. Contacts over the norm bound are scaled onto it first.
  Vector initial_guess;

  int actionSize() const { return dimension * contact_count; }  ///< d*l
  int variableCount() const { return horizon * actionSize(); }  ///< h*d*l
};

/// Throws std::invalid_argument naming the first inconsistent size or value.
void validate(const MpcProblem& problem, int feature_size);

/// The previous solution (h*d*l) shifted by one step, its last action repeated: the warm
/// start for the next control step (resized to `horizon` actions of `action_size`).
Vector shiftedWarmStart(const Vector& previous, int action_size, int horizon);

struct MpcSettings {
  /// NLopt algorithm; it must take inequality constraints: LD_SLSQP (default), LD_MMA,
  /// LD_CCSAQ or LN_COBYLA (derivative-free, for comparison). See algorithmFromName().
  nlopt_algorithm algorithm = NLOPT_LD_SLSQP;
  double ftol_rel = 1e-12;    ///< on the (scaled) cost
  double xtol_rel = 1e-8;     ///< on x / a_max
  int max_evaluations = 500;  ///< objective evaluations per solve
  double max_time = 0.0;      ///< s per solve (0: none); on expiry the best feasible iterate
  double constraint_tolerance = 1e-9;  ///< in units of a_max (every constraint is scaled)
  double active_tolerance = 1e-6;      ///< a constraint within this of its bound is active
  bool prune_strain = true;            ///< provable pruning of strain bounds (strain_rows.hpp)
  /// Infeasible start: after the least-violation action, minimise the cost with the bounds
  /// relaxed halfway to it (mpc_solver.hpp); false (default): the least-violation action alone.
  bool recover_with_cost = false;
};

/// NLOPT_LD_SLSQP for "LD_SLSQP" etc.; std::invalid_argument for a name NLopt does not know
/// or an algorithm that cannot take inequality constraints.
nlopt_algorithm algorithmFromName(const std::string& name);

struct MpcResult {
  Vector actions;             ///< the whole plan, h*d*l (m)
  Vector first_action;        ///< a_0 (d*l, m): the action to apply
  Vector predicted_markers;   ///< s_1 = s_0 + M a_0 (d*e, m)
  Vector predicted_kappa;     ///< kappa(s_1) (o): the one-step prediction for tracking_error
  double cost = 0.0;          ///< C at the returned plan
  double initial_cost = 0.0;  ///< C at x = 0 (no motion)
  nlopt_result status = NLOPT_FAILURE;
  std::string status_name;  ///< "XTOL_REACHED", ... or "INFEASIBLE_START" etc.
  int evaluations = 0;      ///< objective evaluations (NLopt's numevals)
  double solve_time_s = 0.0;
  int constraint_count = 0;         ///< inequality constraints passed to the solver
  int strain_rows_pruned = 0;       ///< strain bounds provably inactive, not passed
  int active_constraints = 0;       ///< within active_tolerance of their bound at the plan
  double max_violation = 0.0;       ///< largest constraint value at the plan, units of a_max
  bool budget_hit = false;          ///< max_time or max_evaluations stopped the solver
  bool used_best_feasible = false;  ///< the plan is an earlier feasible iterate (mpc_solver.hpp)
  bool scaled_down = false;         ///< the plan is an iterate scaled toward 0 until feasible
  /// The strain was already outside its bounds: the plan is the single action that
  /// minimises the worst predicted violation (see MpcSolver), the cost is not optimised.
  bool infeasible_start = false;
  double worst_violation_before = 0.0;  ///< max over e of the bound excess at s_0 (strain units)
  double worst_violation_after = 0.0;   ///< the same, predicted after a_0
};

}  // namespace softafford::mpc
