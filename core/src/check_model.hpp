// `softafford check-model`: verifies a DeformationModel's derivatives numerically and times it.
//
// For each Jacobian mode (step, static) it compares jacobian() with central finite
// differences of the model's own converged map (step() from the starting state, or
// solveStatic() from the starting positions), checks vectorJacobianProduct() against J^T g for
// a seeded random g, and times step, solveStatic, jacobian and VJP.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "softafford/deformation_model.hpp"

namespace softafford::core {

struct CheckModelOptions {
  /// Central-difference step on each action component, m. <= 0: 1e-5 x the mesh's
  /// bounding-box diagonal.
  double fd_step = 0.0;
  /// Action of the base step / static solve (size d*l). Empty: a seeded random action of
  /// length 1e-3 x the bounding-box diagonal per contact.
  Vector action;
  std::uint64_t seed = 0;  ///< for the default action and the VJP's random g
  int timing_repeats = 5;  ///< timings are medians over this many calls
};

/// The checks of one Jacobian mode.
struct ModeCheckResult {
  bool ran = false;                        ///< false when the forward map failed (see error)
  std::string error;                       ///< RuntimeFault text, if any
  double jacobian_fd_max_rel_error = 0.0;  ///< max_j ||J_j - FD_j|| / ||FD_j||
  double vjp_rel_error = 0.0;              ///< ||vjp - J^T g|| / ||J^T g||
  SolveReport forward;                     ///< the base step / static solve
  SolveReport jacobian;                    ///< jacobian() report
  SolveReport vjp;                         ///< vectorJacobianProduct() report
  double forward_ms = 0.0, jacobian_ms = 0.0, vjp_ms = 0.0;
  bool forward_converged_in_fd = true;  ///< every FD forward solve converged
};

struct CheckModelReport {
  int dimension = 0, nodes = 0, elements = 0, contacts = 0, fixed = 0;
  double fd_step = 0.0;
  ModeCheckResult step, statics;
};

/// Runs the checks. The model's contacts must be set. The model's state is restored at the
/// end. Throws RuntimeFault if the action has the wrong size.
CheckModelReport checkModel(DeformationModel& model, const CheckModelOptions& options = {});

/// The report as a JSON object (see docs/performance.md for the fields).
std::string checkModelJson(const CheckModelReport& report);

}  // namespace softafford::core
