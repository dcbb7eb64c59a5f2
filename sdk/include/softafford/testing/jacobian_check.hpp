// Finite-difference checks of analytic Jacobians, for plugin authors' unit tests.
//
//   #include <softafford/testing/jacobian_check.hpp>
//   using softafford::testing::checkFeatureJacobian;
//   const auto result = checkFeatureJacobian(feature, s);
//   EXPECT_LE(result.max_relative_error, 1e-7) << result.describe();
//
// The numeric Jacobian is built column by column with central differences
//   D(h) = (f(x + h e_j) - f(x - h e_j)) / (2 h),
// refined by one Richardson step (4 D(h/2) - D(h)) / 3, whose truncation error is O(h^4).
// The step is h = relative_step * |x|_inf (relative_step if x = 0) unless absolute_step > 0
// is given. Near a kink or singularity (|x| much larger than the distance to it) pass a
// smaller absolute_step: differences that straddle the kink are not derivatives.
//
// Error measure: for every entry, |A_ij - N_ij| / max(|A_ij|, |N_ij|, floor), where A is the
// analytic and N the numeric Jacobian and floor = relative_floor * max_ij |N_ij| (so entries
// that are zero up to round-off do not count as large relative errors). The result names the
// worst entry. Entries that are non-finite in either Jacobian make the error infinite.
#pragma once

#include <functional>
#include <string>

#include "softafford/deformation_model.hpp"
#include "softafford/feature_descriptor.hpp"
#include "softafford/types.hpp"

namespace softafford::testing {

struct JacobianCheckOptions {
  double relative_step = 1e-4;   ///< h relative to |x|_inf
  double absolute_step = 0.0;    ///< if > 0, used as h instead (units of x)
  bool richardson = true;        ///< one Richardson refinement (4 more evaluations per column)
  double relative_floor = 1e-6;  ///< floor of the error's denominator, relative to max |N|
};

struct JacobianCheckResult {
  double max_relative_error = 0.0;       ///< the measure described above, over all entries
  double max_absolute_error = 0.0;       ///< max_ij |A_ij - N_ij|
  Index worst_row = -1, worst_col = -1;  ///< entry of max_relative_error (-1: empty Jacobian)
  double analytic_at_worst = 0.0, numeric_at_worst = 0.0;
  double step = 0.0;  ///< h used
  Matrix numeric;     ///< N, for inspection

  bool passed(double tolerance) const { return max_relative_error <= tolerance; }
  /// "max rel err 3.1e-10 at (2, 5): analytic 0.5, numeric 0.50000000015; max abs err ..."
  std::string describe() const;
};

/// Compares `analytic` (rows: size of f, columns: size of x) with central differences of `f`
/// at `x`. Throws std::invalid_argument if the sizes disagree.
JacobianCheckResult checkJacobian(const std::function<Vector(const Vector&)>& f, const Vector& x,
                                  const Matrix& analytic, const JacobianCheckOptions& options = {});

/// Checks feature.jacobian(s) against differences of feature.value (the feature must be
/// configured, and its target() called first if it latches a reference, as `distance` with
/// `line_deviation` does).
JacobianCheckResult checkFeatureJacobian(const FeatureDescriptor& feature, const Vector& s,
                                         const JacobianCheckOptions& options = {});

/// Checks a model's deformation Jacobian dq/da (d*n x d*l) at `action` (d*l, m), from the
/// model's current state (q0, v0):
/// - JacobianMode::Step: analytic J from jacobian(Step) after step(action) from (q0, v0);
///   numeric from step(action +- h e_j), each from (q0, v0);
/// - JacobianMode::Static: the same with solveStatic().
/// Afterwards the model holds the state reached by the unperturbed action. An unconverged
/// solve throws RuntimeFault (the comparison would be meaningless). Use an absolute_step
/// small against the mesh size but well above the solver's tolerance (e.g. 1e-6 m).
JacobianCheckResult checkModelJacobian(DeformationModel& model, const Vector& action,
                                       JacobianMode mode, const JacobianCheckOptions& options = {});

/// Checks model.vectorJacobianProduct(mode, dL_dq) against dL_dq^T J from model.jacobian(mode)
/// at the current state (no differences; both analytic). Returns the same error measure with
/// the VJP as a 1 x (d*l) "Jacobian" compared to (J^T dL_dq)^T.
JacobianCheckResult checkVectorJacobianProduct(DeformationModel& model, JacobianMode mode,
                                               const Vector& dL_dq);

}  // namespace softafford::testing
