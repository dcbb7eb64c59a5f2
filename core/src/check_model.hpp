// `softafford check-model`: verifies a DeformationModel's derivatives numerically and times it.
//
// Two instances of the model take part: the model under test, with the pipeline's settings,
// and a reference built from the same parameters whose forward solves are converged far below
// the finite-difference step (DeformationModel::convergeForwardSolves). For each Jacobian mode
// (step, static):
//  1. the reference solves the base action a0 (from the same start) to the converged state
//     q*, and central differences of its converged map give the reference Jacobian;
//  2. the model under test solves a0 with its own settings; if that solve did not converge
//     (e.g. a fixed budget of 10 PD iterations), how far it is from the converged map is
//     reported apart (MapGap), as what the controller's model actually does;
//  3. the model under test is put in the converged state q* (setState) and its jacobian()
//     and vectorJacobianProduct() are compared with the reference Jacobian and with J^T g.
// The verdict is on 3, with bounds that scale with the tolerance the Jacobian and VJP solves
// state (SolveReport::tolerance); FAILED means a derivative is wrong. A reference that does not
// converge makes the check inconclusive, never FAILED.
#pragma once

#include <cstdint>
#include <string>

#include "softafford/deformation_model.hpp"

namespace softafford::core {

struct CheckModelOptions {
  /// Central-difference step on each action component, m. <= 0: 1e-5 x the mesh's
  /// bounding-box diagonal.
  double fd_step = 0.0;
  /// Tolerance asked of the reference's forward solves, m. <= 0: 1e-6 x the FD step.
  double reference_tolerance = 0.0;
  /// Action of the base step / static solve (size d*l). Empty: a seeded random action of
  /// length 1e-3 x the bounding-box diagonal per contact.
  Vector action;
  std::uint64_t seed = 0;  ///< for the default action and the VJP's random g
  int timing_repeats = 5;  ///< timings are medians over this many calls
};

/// The bounds of the verdict: on the Jacobian max(kJacobianFloor, kToleranceFactor tau), on
/// the VJP max(kVjpFloor, kToleranceFactor tau), tau the larger tolerance stated by the
/// Jacobian and VJP solves; kUnstatedVjpBound when neither states one.
inline constexpr double kJacobianFloor = 1e-5;  ///< FD truncation and reference noise
inline constexpr double kVjpFloor = 1e-12;      ///< round-off of J^T g against one adjoint
inline constexpr double kToleranceFactor = 100.0;
inline constexpr double kUnstatedVjpBound = 1e-8;

/// The pipeline's own forward solve against the converged map, when it did not converge.
struct MapGap {
  bool computed = false;
  double max_node_gap_m = 0.0;  ///< max_i |q_i(pipeline) - q_i(converged)|
  double relative_gap = 0.0;    ///< ||q(pipeline) - q*|| / ||q* - q0||
  /// max_j ||FD_j(pipeline map) - FD_j(converged map)|| / ||FD_j(converged map)||
  double map_derivative_gap = 0.0;
  /// jacobian() at the pipeline's own state against FD of the pipeline's map (what the
  /// controller uses against how its model really responds)
  double jacobian_vs_pipeline_map = 0.0;
};

/// The checks of one Jacobian mode.
struct ModeCheckResult {
  bool ran = false;                        ///< false when a forward map failed (see error)
  std::string error;                       ///< RuntimeFault text, if any
  double jacobian_fd_max_rel_error = 0.0;  ///< max_j ||J_j - FD_j|| / ||FD_j||, at q*
  double vjp_rel_error = 0.0;              ///< ||vjp - J^T g|| / ||J^T g||, at q*
  double jacobian_bound = 0.0, vjp_bound = 0.0;
  SolveReport forward;            ///< the pipeline's base step / static solve
  SolveReport reference_forward;  ///< the reference's
  SolveReport jacobian;           ///< jacobian() report (at q*)
  SolveReport vjp;                ///< vectorJacobianProduct() report (at q*)
  double forward_ms = 0.0, jacobian_ms = 0.0, vjp_ms = 0.0;
  bool reference_converged = true;  ///< the reference's base and every FD solve converged
  MapGap pipeline;                  ///< computed when `forward` did not converge

  /// The reference converged: the figures say whether the derivatives are right.
  bool conclusive() const { return ran && reference_converged; }
  bool passed() const {
    return conclusive() && jacobian.converged && vjp.converged &&
           jacobian_fd_max_rel_error <= jacobian_bound && vjp_rel_error <= vjp_bound;
  }
};

struct CheckModelReport {
  int dimension = 0, nodes = 0, elements = 0, contacts = 0, fixed = 0;
  double fd_step = 0.0;
  std::string reference_solver;  ///< from convergeForwardSolves; "" = the model as configured
  double reference_tolerance = 0.0;
  ModeCheckResult step, statics;

  bool conclusive() const { return step.conclusive() && statics.conclusive(); }
  bool passed() const { return step.passed() && statics.passed(); }
  /// "passed", "FAILED" (a derivative is wrong, or its solve failed) or "inconclusive".
  std::string verdict() const;
};

/// Runs the checks on `model` (contacts set) against `reference`, a second instance built
/// from the same parameters: its contacts are set here and its forward solves converged
/// with convergeForwardSolves(). Both models' states are restored at the end. Throws
/// RuntimeFault if the action has the wrong size or the two meshes differ.
CheckModelReport checkModel(DeformationModel& model, DeformationModel& reference,
                            const CheckModelOptions& options = {});

/// The report as a JSON object (the fields: docs/writing-plugins.md, "A deformation model").
std::string checkModelJson(const CheckModelReport& report);

}  // namespace softafford::core
