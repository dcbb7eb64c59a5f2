#include "model_stage.hpp"

#include <string>

namespace softafford::core {

void ModelStage::step(const Vector& action, int step) {
  if (!model_) return;
  const SolveReport report = model_->step(action);
  if (report.fixed_budget) {
    ++fixed_budget_;  // the configured budget: not a failure
  } else if (!report.converged && ++unconverged_ == 1) {
    logger_.warn("model", "step " + std::to_string(step) + " did not reach its tolerance (" +
                              report.method + "): " + report.message +
                              " (further ones are counted in "
                              "summary.json: unconverged_model_steps)");
  }
}

}  // namespace softafford::core
