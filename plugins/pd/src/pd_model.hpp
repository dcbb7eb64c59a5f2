// The differentiable Projective Dynamics tissue model (paper Sec. III-B; plugin `pd`).
//
// step(): one implicit-Euler step, g(q) = 1/(2 dt^2) ||M^{1/2}(q - y)||^2 + sum_i E_i(q),
// y = q + dt v + dt^2 g, minimised by PD local/global iterations (or Newton) with the fixed and
// contact nodes eliminated (prescribed exactly). solveStatic(): the same without inertia.
// jacobian()/vectorJacobianProduct(): implicit differentiation of grad g = 0 at the current
// state with the exact Hessian H = A - dA (A: the constant PD matrix, dA: the projections'
// derivative), solved by CG/MINRES preconditioned with A's CHOLMOD factor or by the paper's
// fixed-point scheme (eq. 17). See plugins/pd/README.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hessian_preconditioner.hpp"
#include "krylov.hpp"
#include "mesh_constraints.hpp"
#include "pd_settings.hpp"
#include "pd_system.hpp"
#include "softafford/deformation_model.hpp"
#include "softafford/plugin_context.hpp"

namespace softafford::pd {

class PdModel : public DeformationModel {
 public:
  /// From validated plugin parameters (see pdSchema()). Throws ConfigError.
  PdModel(const Value& params, const PluginContext& context);
  /// From a mesh and parsed settings (tests, benchmarks). Throws MeshError / RuntimeFault.
  PdModel(Mesh mesh, NodeList fixed, PdSettings settings, std::string name = "pd");

  const Mesh& mesh() const override { return mesh_; }
  double timeStep() const override { return settings_.dt; }
  const NodeList& fixedNodes() const override { return fixed_; }
  void setContacts(const NodeList& nodes) override;
  const NodeList& contactNodes() const override { return contacts_; }
  void reset() override;
  const Vector& positions() const override { return q_; }
  const Vector& velocities() const override { return v_; }
  void setState(const Vector& q, const Vector& v) override;
  SolveReport step(const Vector& action) override;
  SolveReport solveStatic(const Vector& action) override;
  SolveReport jacobian(JacobianMode mode, Matrix& J) override;
  SolveReport vectorJacobianProduct(JacobianMode mode, const Vector& dL_dq, Vector& dL_da) override;
  bool providesContactJacobians() const override { return true; }
  /// S = H_cc - B^T Z: the exact Hessian's contact block plus its coupling to the free dofs
  /// through the Jacobian's free rows Z (B = -H_fc).
  SolveReport contactJacobians(JacobianMode mode, Matrix& J, Matrix& S) override;
  /// Newton with the Hessian preconditioner for step() and solveStatic(), to `tolerance` m.
  std::string convergeForwardSolves(double tolerance) override;
  void strain(StrainMeasure measure, Vector& per_element,
              SparseMatrix* gradient = nullptr) const override;
  double totalStrainEnergy() const override;

  // Beyond the SDK interface (tests, benchmarks, diagnostics).
  /// Objective g after each iteration of the last step()/solveStatic() (entry 0: the start).
  /// With local/global, the value after the last iteration is recorded only if
  /// recordObjectiveTrace(true) was called (it costs one more local step).
  const std::vector<double>& lastObjectiveTrace() const { return trace_; }
  void recordObjectiveTrace(bool on) { record_trace_ = on; }
  /// Jacobian solves start from the span of the last Jacobians of the same mode (the
  /// energy-norm closest combination), and the `hessian` preconditioner reuses an earlier
  /// factor; this forgets all of them.
  void clearWarmStart() {
    for (Eigen::MatrixXd& w : warm_jacobian_) w.resize(0, 0);
    for (std::vector<Eigen::MatrixXd>& h : jacobian_history_) h.clear();
    for (HessianPreconditioner& h : hessian_preconditioner_) h.markStale();
  }
  /// Numeric factorisations of the Hessian preconditioner so far (step, static modes).
  int hessianFactorizations(JacobianMode mode) const {
    return hessian_preconditioner_[mode == JacobianMode::Step ? 0 : 1].factorizations();
  }
  /// PD elastic energy sum_i w_i/2 ||F_i - P(F_i)||^2 at the current state (J).
  double elasticEnergy();
  /// Elastic forces -dE/dq at the current state on every node (d*n, N).
  Vector elasticForces();
  const PdSettings& settings() const { return settings_; }
  PdSettings& mutableSettings() { return settings_; }
  PdSystem& system() { return *system_; }
  /// The state reset() returns to: the rest mesh, or with `settle: true` the static
  /// equilibrium under gravity of the last setContacts() (pd_settle.cpp).
  const Vector& initialPositions() const { return settled_.size() ? settled_ : mesh_.rest; }

 private:
  void initialise();
  /// `settle: true`: from the rest mesh, solves static equilibrium under gravity with fixed
  /// nodes at rest and the contacts held at their rest positions; keeps it as the initial
  /// state (reset()). Throws RuntimeFault if the static solve does not converge.
  void settle();
  Eigen::MatrixXd stateMatrix(const Vector& q) const;
  Vector stateVector(const Eigen::MatrixXd& X) const;
  void checkAction(const Vector& action, const char* what) const;
  void prescribe(Eigen::MatrixXd& X, const Eigen::MatrixXd& current, const Vector& action) const;
  SolveReport solveForward(SystemMode mode, const Eigen::MatrixXd* Y, Eigen::MatrixXd& X,
                           const IterationSettings& it);
  SolveReport localGlobal(SystemMode mode, const Eigen::MatrixXd* Y, Eigen::MatrixXd& X,
                          const IterationSettings& it);
  SolveReport newton(SystemMode mode, const Eigen::MatrixXd* Y, Eigen::MatrixXd& X,
                     const IterationSettings& it);
  /// Solves H X = B (columns in parallel) with the sensitivity solver `s`. Where CG meets
  /// negative curvature, MINRES takes over; without `allow_minres` the column is left as CG
  /// stopped and *negative_curvature is set instead (Newton then takes a PD step).
  SolveReport solveSensitivity(SystemMode mode, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                               const SensitivitySettings& s, bool allow_minres = true,
                               bool* negative_curvature = nullptr,
                               const Eigen::MatrixXd* HX = nullptr);
  /// One pass of the configured iteration over the columns of B, preconditioned by
  /// `hessian_factor` if given, else by the PD matrix.
  std::vector<KrylovStats> solveColumns(SystemMode mode, const Eigen::MatrixXd& B,
                                        Eigen::MatrixXd& X, const SensitivitySettings& s,
                                        const CholmodFactor* hessian_factor, bool allow_minres,
                                        bool* minres_used, const Eigen::MatrixXd* HX = nullptr);

  std::string name_;
  Mesh mesh_;
  NodeList fixed_, contacts_;
  PdSettings settings_;
  MeshConstraints built_;
  std::unique_ptr<PdSystem> system_;
  Vector q_, v_;
  Vector settled_;  ///< the settled initial state (empty: the rest mesh)
  std::vector<double> trace_;
  bool record_trace_ = false;
  std::vector<std::unique_ptr<CholmodFactor::Workspace>> workspaces_;
  Eigen::MatrixXd warm_jacobian_[2];  ///< last free rows of J per mode (initial guesses)
  /// The Jacobians before the last (free rows, newest first) per mode: with the last one they
  /// span the next solve's initial guess (pd_sensitivity.cpp).
  std::vector<Eigen::MatrixXd> jacobian_history_[2];
  /// Per mode: the Hessian factor of jacobian.preconditioner and of Newton's solves.
  HessianPreconditioner hessian_preconditioner_[2];
};

}  // namespace softafford::pd
