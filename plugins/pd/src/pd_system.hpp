// The discrete PD system of one mesh: lumped masses, constraint groups, the constant global
// matrices (factored once per boundary set with CHOLMOD, one n_f x n_f factor shared by all
// coordinates), the local/global pieces, and the exact Hessian of the PD energy.
//
// Boundary conditions are exact: fixed and contact nodes are eliminated from the unknowns
// (their positions are prescribed), so a contact node follows its action exactly and fixed
// nodes never move. Positions are handled as n x d column-major node matrices X (row i is
// node i); free-dof vectors are node-major (dof = d * free_index + axis).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "cholmod_factor.hpp"
#include "constraint_group.hpp"
#include "softafford/config_error.hpp"
#include "softafford/types.hpp"

namespace softafford::pd {

enum class SystemMode { Step, Static };

/// The step matrix M/dt^2 + L of a boundary set is not numerically positive definite; carries
/// the scales that explain why (see step_matrix_diagnosis.hpp).
class StepMatrixError : public RuntimeFault {
 public:
  StepMatrixError(const std::string& what, double min_inertia, double max_stiffness)
      : RuntimeFault(what), min_inertia(min_inertia), max_stiffness(max_stiffness) {}
  double min_inertia;    ///< min_i m_i / dt^2 over the nodes, kg/s^2
  double max_stiffness;  ///< max_i L_ii, the PD Laplacian's largest diagonal entry, N/m
};

/// Exact Hessian of the objective restricted to free dofs, and the right-hand sides of the
/// sensitivity systems: H_ff (d n_f square, row-major CSR) and B = -H_fc E (d n_f x d l), so
/// that dq_free/da = H_ff^{-1} B.
struct PdHessian {
  Eigen::SparseMatrix<double, Eigen::RowMajor> H;
  Eigen::MatrixXd B;
};

class PdSystem {
 public:
  PdSystem(int dimension, int node_count, std::vector<ConstraintGroup> groups, Vector node_mass,
           double dt, Vector gravity, int threads);

  int dim() const { return d_; }
  int nodeCount() const { return n_; }
  int freeCount() const { return static_cast<int>(free_nodes_.size()); }
  int contactCount() const { return static_cast<int>(contact_nodes_.size()); }
  double dt() const { return dt_; }
  int threads() const { return threads_; }
  const Vector& nodeMass() const { return mass_; }
  const Vector& gravity() const { return gravity_; }
  std::vector<ConstraintGroup>& groups() { return groups_; }
  const std::vector<int>& freeNodes() const { return free_nodes_; }
  const std::vector<int>& contactNodes() const { return contact_nodes_; }
  int freeIndex(int node) const { return free_index_[node]; }

  /// Declares the prescribed nodes and refactorises (both modes' factors). Throws
  /// StepMatrixError if the step matrix cannot be factorised.
  void setBoundary(const std::vector<int>& fixed, const std::vector<int>& contacts);
  /// The factor of the constant matrix A_ff for `mode`; throws RuntimeFault if singular
  /// (a static problem needs fixed or contact nodes in every connected part).
  const CholmodFactor& factor(SystemMode mode);

  /// Local step at X: fills Pstack (sum K x d) and returns the elastic energy.
  double project(const Eigen::MatrixXd& X, Eigen::MatrixXd* Pstack);
  /// Objective g(X): Step: sum_free m/(2 dt^2) |x - y|^2 + E(X); Static: E(X) - sum_free m g.x.
  /// `Y` is the inertial prediction (Step only). Pstack receives the projections.
  double objective(SystemMode mode, const Eigen::MatrixXd& X, const Eigen::MatrixXd* Y,
                   Eigen::MatrixXd* Pstack);
  /// Right-hand side of the global step on every node: Step: M Y/dt^2 + S^T P; Static:
  /// M g + S^T P; minus the coupling A_fb X_b (prescribed rows of X are read).
  Eigen::MatrixXd globalRhs(SystemMode mode, const Eigen::MatrixXd& X, const Eigen::MatrixXd* Y,
                            const Eigen::MatrixXd& Pstack) const;
  /// One global step: the free rows of X become A_ff^{-1} rhs_f.
  void globalSolve(SystemMode mode, const Eigen::MatrixXd& rhs, Eigen::MatrixXd& X);
  /// Gradient of the objective on the free dofs (node-major), given the projections at X.
  Vector gradient(SystemMode mode, const Eigen::MatrixXd& X, const Eigen::MatrixXd* Y,
                  const Eigen::MatrixXd& Pstack) const;

  /// dE/dX = L X - S^T P on every node (n x d), given the projections at X.
  Eigen::MatrixXd elasticGradient(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Pstack) const;

  /// Assembles the exact Hessian at X (see PdHessian). The returned object lives in *this;
  /// a call with the mode and positions of the previous one returns it unchanged.
  const PdHessian& assembleHessian(SystemMode mode, const Eigen::MatrixXd& X);

  /// The exact Hessian's block on the contact dofs at X, (d l) x (d l) dense, contact order
  /// (dof d * contact + axis): the constant matrix of `mode` minus the projections' derivative.
  Eigen::MatrixXd contactHessian(SystemMode mode, const Eigen::MatrixXd& X);

  /// The Hessian last assembled.
  const PdHessian& hessian() const { return hessian_; }
  /// y = H x for dof vectors stacked as columns (parallel over rows when not nested).
  void multiplyHessian(const Eigen::MatrixXd& x, Eigen::MatrixXd& y) const;
  /// z = A_ff^{-1} r for dof-vector columns (the PD preconditioner), one CHOLMOD solve.
  void applyPreconditioner(SystemMode mode, const Eigen::MatrixXd& r, Eigen::MatrixXd& z,
                           CholmodFactor::Workspace* workspace);

  /// Free rows of X as a dof vector, and back.
  Vector gatherFree(const Eigen::MatrixXd& X) const;
  void scatterFree(const Vector& dofs, Eigen::MatrixXd& X) const;
  void addToFree(const Vector& dofs, double scale, Eigen::MatrixXd& X) const;

  /// Total number of projection rows (sum over constraints of K).
  int projectionRows() const { return projection_rows_; }

 private:
  void buildConstantMatrices();
  void buildHessianPattern();
  const Eigen::SparseMatrix<double>& fullMatrix(SystemMode mode) const;

  int d_, n_;
  std::vector<ConstraintGroup> groups_;
  std::vector<int> group_row_offset_;
  int projection_rows_ = 0;
  Vector mass_;
  double dt_;
  Vector gravity_;
  int threads_;

  Eigen::SparseMatrix<double> laplacian_;                        // n x n: sum w G G^T
  Eigen::SparseMatrix<double> step_full_;                        // M/dt^2 + laplacian
  Eigen::SparseMatrix<double, Eigen::RowMajor> projection_map_;  // n x rows: w G

  std::vector<int> free_nodes_, contact_nodes_, free_index_, contact_index_;
  std::vector<char> prescribed_;
  CholmodFactor step_factor_, static_factor_;
  std::string static_error_;

  // Subtracts one element's Hessian correction Hv ((NN D)^2, row-major) from H's values at
  // `offsets` (its pair_position_ entries) and adds its free-contact blocks to B.
  template <int D, int NN>
  void scatterCorrection(const int* nodes, const int* offsets, const double* Hv, double* values,
                         Eigen::MatrixXd& B) const;

  // Hessian pattern: block-row structure of free nodes.
  PdHessian hessian_;
  SystemMode assembled_mode_ = SystemMode::Step;
  Eigen::MatrixXd assembled_at_;  // positions of the last assembly (empty: none)
  Vector constant_values_step_, constant_values_static_;
  Eigen::MatrixXd coupling_constant_;  // -L_fc (x) I
  // per group, count*NN*NN: offset in H's values of the first row of each element block
  // (a, b), -1 if absent (the block's rows follow at the stride of node a's rows)
  std::vector<std::vector<int>> pair_position_;
  std::vector<std::vector<std::vector<int>>> colours_;  // per group: constraints by colour
  std::vector<std::vector<int>> in_order_;              // per group: 0 .. count-1
};

}  // namespace softafford::pd
