// FemModel: a nonlinear finite-element tissue model (linear triangles or tetrahedra) with
// implicit Euler and quasi-static solves by Newton's method, exact Jacobians dq/da.
//
// Step (dynamic mode): q_{k+1} = argmin_q 1/(2 h^2) |q - q_k - h v_k|_M^2 + E(q) - f.(q - X),
// with fixed nodes at rest and contact nodes at their previous position plus the action;
// v_{k+1} = (q_{k+1} - q_k) / h. M is the lumped mass, f the external load (gravity and
// `loads`, dead loads). Quasi-static: the same without the inertia term, v = 0.
// Contacts and fixed nodes are Dirichlet DoFs, eliminated from the system; the free block
// H_ff of the Hessian H = M/h^2 + K (K alone for static) is factorised with CHOLMOD.
// Jacobian: J_free = -H_ff^{-1} H_fc at the current state, contact rows identity, fixed rows 0.
#pragma once

#include <Eigen/CholmodSupport>
#include <Eigen/SparseLU>
#include <memory>
#include <string>
#include <vector>

#include "fem_elastic_system.hpp"
#include "fem_loads.hpp"
#include "softafford/deformation_model.hpp"

namespace softafford::fem {

enum class StepMode {
  Dynamic,      ///< step() is one implicit Euler step
  QuasiStatic,  ///< step() solves equilibrium (like solveStatic); Step Jacobian = Static
};

struct NewtonSettings {
  /// Converged when |r_free| <= tolerance * max(|r_0|, |f_ext|) (or at round-off level).
  double tolerance = 1e-10;
  int max_iterations = 50;
  bool line_search = true;  ///< backtracking (Armijo) on the total potential
};

struct FemSettings {
  ElasticParameters elastic;
  double dt = 0.01;  ///< s
  StepMode mode = StepMode::Dynamic;
  Vector gravity;  ///< m/s^2, size d; empty for none
  NewtonSettings newton;
  std::vector<LoadSpec> loads;
  NodeList fixed;
};

class FemModel : public DeformationModel {
 public:
  /// Throws MeshError / std::invalid_argument for an unusable mesh or settings.
  FemModel(Mesh mesh, FemSettings settings);
  ~FemModel() override;

  const Mesh& mesh() const override { return mesh_; }
  double timeStep() const override { return settings_.dt; }
  const NodeList& fixedNodes() const override { return settings_.fixed; }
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
  /// Newton to a relative residual of at most 1e-12 (or round-off), line search on: the
  /// nodal `tolerance` has no direct counterpart in a residual test.
  std::string convergeForwardSolves(double tolerance) override;
  void strain(StrainMeasure measure, Vector& per_element,
              SparseMatrix* gradient = nullptr) const override;
  double totalStrainEnergy() const override;

  // --- beyond the interface (benchmarks and tests) ---
  const FemSettings& settings() const { return settings_; }
  const ElasticSystem& elastic() const { return elastic_; }
  /// Replaces the external nodal forces of `loads` by f (d*n, N); gravity is kept apart.
  void setNodalLoads(const Vector& f);
  /// Scales loads and gravity (default 1), e.g. for load stepping.
  void setLoadScale(double scale) { load_scale_ = scale; }
  /// The external force now applied (d*n, N): scale * (loads + M g).
  Vector externalForce() const;
  /// Elastic energy E(q) at the current state, J.
  double elasticEnergy() const;
  /// |r_free| at each Newton iterate of the last nonlinear solve (N).
  const std::vector<double>& residualHistory() const { return residual_history_; }

 private:
  // Potential, gradient and Hessian blocks at one configuration.
  struct Assembly {
    double potential = 0.0;            // J: E(q) - f.(q - X) (+ inertia term)
    double potential_magnitude = 0.0;  // J: sum of the terms' magnitudes (round-off scale)
    double force_magnitude = 0.0;      // N: magnitude of the gradient's terms (round-off)
    ElasticEvaluation elastic;
    Vector gradient;        // d*n, dPotential/dq
    SparseMatrix hff, hfc;  // Hessian blocks: free x free, free x (d*l contact DoFs)
  };
  // `inertia_target` is y = q_k + h v_k for a dynamic step, null for statics.
  void assemble(const Vector& q, const Vector* inertia_target, bool hessian, Assembly& out) const;
  double potential(const Vector& q, const Vector* inertia_target, bool& admissible) const;
  // CHOLMOD factorisation of hff; false if it is not positive definite.
  bool factorize(const SparseMatrix& hff);
  // For Newton directions: factorises hff, or hff + tau |diag(hff)| with the smallest tau in
  // 1e-8, 1e-7, ... that is positive definite (a descent direction close to Newton's).
  // Returns tau (0: exact) or -1 if even large shifts fail.
  double factorizeForDescent(const SparseMatrix& hff);
  // Solves H_ff X = B with the factorisation made by linearise() (CHOLMOD or sparse LU).
  Matrix solveFree(const Matrix& B);
  // Newton iterations on the free DoFs of q (Dirichlet values already in q).
  SolveReport newton(Vector& q, const Vector* inertia_target, double force_scale);
  // One continuation sub-increment: contacts move by `increment`, predictor, then Newton.
  SolveReport increment(Vector& q, const Vector* inertia_target, const Vector& increment);
  SolveReport solve(bool inertia, const Vector& action);
  // Jacobian-side linearisation at q_: factorises the exact H_ff (CHOLMOD, or sparse LU if
  // it is not positive definite) and returns H_fc.
  SolveReport linearise(bool inertia, Assembly& assembly);
  void buildDofMaps();
  bool inertiaFor(JacobianMode mode) const;

  Mesh mesh_;
  FemSettings settings_;
  ElasticSystem elastic_;
  Vector nodal_loads_;
  double load_scale_ = 1.0;
  NodeList contacts_;
  std::vector<int> free_index_;     // per DoF: index among free DoFs, or -1
  std::vector<int> contact_index_;  // per DoF: column of the action, or -1
  std::vector<int> free_dofs_;
  Vector q_, v_;
  std::vector<double> residual_history_;
  // Factorisation of H_ff (CHOLMOD), with the pattern analysed once per DoF layout.
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> cholesky_;
  bool pattern_analysed_ = false;
  std::unique_ptr<Eigen::SparseLU<SparseMatrix>> lu_;  // set when H_ff is indefinite
};

}  // namespace softafford::fem
