// `settle: true`: the initial state is the static equilibrium under gravity.
#include "pd_model.hpp"

#include <string>

#include "softafford/config_error.hpp"

namespace softafford::pd {

void PdModel::settle() {
  settled_.resize(0);
  q_ = mesh_.rest;
  v_ = Vector::Zero(q_.size());
  trace_.clear();
  const Vector hold = Vector::Zero(static_cast<Index>(mesh_.dimension) * contactCount());
  const SolveReport report = solveStatic(hold);
  if (!report.converged)
    throw RuntimeFault("pd: settle: the static equilibrium under gravity did not converge (" +
                       report.method + ", " + std::to_string(report.iterations) +
                       " iterations, residual " + std::to_string(report.residual) +
                       "): " + report.message + "; raise static.iterations");
  settled_ = q_;
  clearWarmStart();
}

}  // namespace softafford::pd
