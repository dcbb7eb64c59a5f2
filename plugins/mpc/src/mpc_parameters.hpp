// The `mpc` controller's parameters: schema (units, bounds, docs) and their reading.
//
//   controller:
//     plugin: mpc
//     horizon: 3                 # actions planned ahead (1..10)
//     discount: 0.9              # alpha of sum_k alpha^k L(kappa_k)
//     algorithm: LD_SLSQP        # NLopt algorithm taking inequality constraints
//     max_time: 0.0              # s per solve (0: no limit)
//     max_evaluations: 500       # objective evaluations per solve
//     jacobian: static           # the linearisation dq/da
//     strain_margin: 0.0         # plan against the strain limit tightened by this
//     infeasible_start: least_violation   # or with_cost (mpc_solver.hpp)
//     half_spaces:               # optional admissible half-planes n^T a_c <= offset
//       - {contact: 0, normal: [1.0, 0.0], offset: 0.0}
//
// The action bound a_max and the strain limit are the pipeline's `limits:` (ControlInput).
#pragma once

#include <memory>
#include <vector>

#include "mpc_problem.hpp"
#include "softafford/model_query.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/value.hpp"

namespace softafford::mpc {

struct MpcControllerOptions {
  int horizon = 3;
  double discount = 0.9;
  MpcSettings settings;  ///< algorithm, max_time, max_evaluations, tolerances
  JacobianMode jacobian = JacobianMode::Static;
  /// Strain units: the MPC plans against [min + margin, max - margin] of limits.strain_limit.
  double strain_margin = 0.0;
  std::vector<HalfSpace> half_spaces;
  /// The `half_spaces` entries as written, for errors located there once the contact count
  /// is known (reset()); empty for options built in code.
  std::vector<Value> half_space_entries;
};

std::shared_ptr<const ParameterSchema> mpcSchema();

/// Reads a validated section; an unknown algorithm is a ConfigError at `algorithm`.
MpcControllerOptions mpcOptionsFrom(const Value& params);

}  // namespace softafford::mpc
