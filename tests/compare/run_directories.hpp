// Run directories for the compare and plot tests: real short runs of a shipped pipeline, and
// hand-written ones with known figures.
#pragma once

#include <optional>
#include <string>

namespace softafford::test {

/// `softafford run configs/paper/pretension_jt.yaml --set max_steps=STEPS --set seed=SEED`
/// into a fresh directory; returns it (empty on failure, with the reason in `error`).
std::string shortPretensionRun(int seed, int steps, std::string& error);

/// A hand-written run directory: summary.json with the given figures (controller in
/// plugins.controller, tracking_error_mean omitted when empty), config.resolved.yaml with a
/// strain limit of 1.4 on the area ratio, and a log.csv of `rows` steps (with a
/// tracking_error column when tracking_error_mean is given).
std::string writtenRun(const std::string& name, const std::string& controller,
                       std::optional<double> tracking_error_mean, double final_loss = 1e-6,
                       int rows = 50);

}  // namespace softafford::test
