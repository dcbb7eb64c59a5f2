// DeformationModel: a simulated tissue mesh that can be stepped and differentiated.
//
// State q (d*n, m) and velocity v (d*n, m/s), node-major (see types.hpp), in the world frame.
// Fixed nodes never move. Contact nodes are driven: each step, every contact node is moved by
// its commanded displacement. An action a (d*l, m) stacks one displacement per contact, in
// the order given to setContacts().
//
// Thread context: all methods are called from the control thread; implementations may use
// threads internally. Errors: ConfigError from factories, RuntimeFault from step/solve calls
// that cannot produce a valid result.
#pragma once

#include <string>
#include <vector>

#include "softafford/mesh.hpp"
#include "softafford/node_selection.hpp"
#include "softafford/strain.hpp"
#include "softafford/types.hpp"

namespace softafford {

/// Which linearisation dq/da is wanted.
enum class JacobianMode {
  Step,    ///< sensitivity of one implicit step (paper eqs. 12-14), inertia included
  Static,  ///< sensitivity of quasi-static equilibrium (mass term dropped; paper eq. 1)
};
const char* jacobianModeName(JacobianMode mode);  ///< "step", "static"

/// Outcome of an iterative solve: how many iterations, the final (relative) residual and
/// whether the tolerance was met. A model never returns an unconverged result silently: it
/// sets converged = false and says why in `message`.
struct SolveReport {
  int iterations = 0;
  double residual = 0.0;
  bool converged = true;
  std::string method;   ///< "pd-local-global", "krylov", "fixed-point", "newton", ...
  std::string message;  ///< empty when converged
  /// The tolerance `residual` had to reach (same unit: m for a nodal change, 1 for a relative
  /// residual); 0 when the solver states none (e.g. a direct solve). `softafford check-model`
  /// scales its bounds on the Jacobian and VJP with it.
  double tolerance = 0.0;
  /// The solver was configured to run a fixed number of iterations (a chosen budget, e.g. the
  /// authors' 10 PD iterations) and used all of it: converged is false by design, which the
  /// run summary counts apart from failures (model_steps_at_fixed_budget).
  bool fixed_budget = false;
};

class DeformationModel {
 public:
  virtual ~DeformationModel() = default;

  /// Rest mesh (positions in m). d = mesh().dimension.
  virtual const Mesh& mesh() const = 0;
  int dimension() const { return mesh().dimension; }
  int nodeCount() const { return mesh().nodeCount(); }
  /// Time step of step(), s.
  virtual double timeStep() const = 0;

  /// Nodes held at their rest positions (from the model's own configuration).
  virtual const NodeList& fixedNodes() const = 0;
  /// Declares the contact nodes driven by actions, in action order (l = nodes.size()).
  /// A contact may not be a fixed node (ConfigError). May refactorize internal matrices.
  virtual void setContacts(const NodeList& nodes) = 0;
  virtual const NodeList& contactNodes() const = 0;
  int contactCount() const { return static_cast<int>(contactNodes().size()); }

  /// Back to the rest state with zero velocity; contacts and markers are kept.
  virtual void reset() = 0;
  /// Current state q (d*n, m) and velocity (d*n, m/s).
  virtual const Vector& positions() const = 0;
  virtual const Vector& velocities() const = 0;
  /// Overwrites the state (e.g. to start from a measured configuration).
  virtual void setState(const Vector& q, const Vector& v) = 0;

  /// Advances one implicit step of timeStep(): each contact node moves by its displacement in
  /// `action` (d*l, m), then the free nodes are solved for.
  virtual SolveReport step(const Vector& action) = 0;
  /// Moves the contacts by `action` (d*l, m) and solves quasi-static equilibrium (no
  /// inertia); velocities are set to zero.
  virtual SolveReport solveStatic(const Vector& action) = 0;

  /// Deformation Jacobian J = dq/da, (d*n) x (d*l), at the current state: in Step mode the
  /// sensitivity of the step that produced the current state (at rest: of a step from rest);
  /// in Static mode that of the equilibrium through the current state. Columns of fixed
  /// nodes' rows are zero; a contact node's own rows are the identity.
  virtual SolveReport jacobian(JacobianMode mode, Matrix& J) = 0;
  /// dL/da = (dL/dq) J (size d*l) with one adjoint solve (paper eq. 15); dL_dq has size d*n.
  virtual SolveReport vectorJacobianProduct(JacobianMode mode, const Vector& dL_dq,
                                            Vector& dL_da) = 0;

  /// Optional, for `softafford check-model`, which calls it on a second instance built from
  /// the same parameters: from now on step() and solveStatic() solve to `tolerance` (m, the
  /// largest nodal change of the last iteration, or the model's nearest equivalent) with a
  /// solver that reaches it, so that finite differences of them are a reference for
  /// jacobian() whatever solver the pipeline configured. Jacobian and VJP settings stay.
  /// Returns what is now used (e.g. "newton, tolerance 1.4e-12 m, at most 200 iterations"),
  /// or "" (the default) when the model has no such setting: check-model then differences
  /// the model as configured, and says so.
  virtual std::string convergeForwardSolves(double tolerance);

  /// Strain of every element at the current state (size: elements). If `gradient` is not
  /// null it receives d strain_e / dq, elements x (d*n), sparse.
  virtual void strain(StrainMeasure measure, Vector& per_element,
                      SparseMatrix* gradient = nullptr) const = 0;
  /// Total strain energy sum_e 1/2 V_e sum_k (s_k - 1)^2 over the singular values s_k of
  /// each element's F (the authors' "actual affordance"), in m^2 (2D) or m^3 (3D).
  virtual double totalStrainEnergy() const = 0;

  /// Markers (feature points) embedded in this model's mesh; s = Phi q (paper eq. 4).
  void setMarkers(std::vector<EmbeddedPoint> markers);
  int markerCount() const { return static_cast<int>(markers_.size()); }
  const std::vector<EmbeddedPoint>& markers() const { return markers_; }
  /// Current marker positions s (d*e, m).
  Vector markerPositions() const { return marker_matrix_ * positions(); }
  /// Phi = ds/dq, (d*e) x (d*n).
  const SparseMatrix& markerMatrix() const { return marker_matrix_; }

 private:
  std::vector<EmbeddedPoint> markers_;
  SparseMatrix marker_matrix_;
};

}  // namespace softafford
