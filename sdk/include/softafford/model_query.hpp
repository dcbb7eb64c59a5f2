// ModelQuery: what a controller may do with the pipeline's deformation model -- read its
// state and ask for derivatives, nothing that advances or changes it.
//
// A DeformationModel is a ModelQuery (deformation_model.hpp adds step, solveStatic, reset,
// setState, setContacts, setMarkers). The core gives model-based controllers a ModelQuery*
// (ControlInput::model), so a controller cannot step the model: `input.model->step(a)` does
// not compile. The core alone steps the model, with every action that was applied, so that
// it mirrors the commanded motion; a controller that stepped it would make it drift from the
// plant.
//
// jacobian() and vectorJacobianProduct() are not const: a model may keep warm starts and
// factorizations between calls (pd, fem). They change no state a query returns.
//
// State q (d*n, m) and velocity v (d*n, m/s), node-major (see types.hpp), in the world frame.
// An action a (d*l, m) stacks one displacement per contact, in contact order.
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

class ModelQuery {
 public:
  virtual ~ModelQuery() = default;

  /// Rest mesh (positions in m). d = mesh().dimension.
  virtual const Mesh& mesh() const = 0;
  int dimension() const { return mesh().dimension; }
  int nodeCount() const { return mesh().nodeCount(); }
  /// Time step of the model's step(), s.
  virtual double timeStep() const = 0;

  /// Nodes held at their rest positions (from the model's own configuration).
  virtual const NodeList& fixedNodes() const = 0;
  /// The contact nodes driven by actions, in action order (l = contactNodes().size()).
  virtual const NodeList& contactNodes() const = 0;
  int contactCount() const { return static_cast<int>(contactNodes().size()); }

  /// Current state q (d*n, m) and velocity (d*n, m/s).
  virtual const Vector& positions() const = 0;
  virtual const Vector& velocities() const = 0;

  /// Deformation Jacobian J = dq/da, (d*n) x (d*l), at the current state: in Step mode the
  /// sensitivity of the step that produced the current state (at rest: of a step from rest);
  /// in Static mode that of the equilibrium through the current state. Columns of fixed
  /// nodes' rows are zero; a contact node's own rows are the identity.
  virtual SolveReport jacobian(JacobianMode mode, Matrix& J) = 0;
  /// dL/da = (dL/dq) J (size d*l) with one adjoint solve (paper eq. 15); dL_dq has size d*n.
  virtual SolveReport vectorJacobianProduct(JacobianMode mode, const Vector& dL_dq,
                                            Vector& dL_da) = 0;

  /// Strain of every element at the current state (size: elements). If `gradient` is not
  /// null it receives d strain_e / dq, elements x (d*n), sparse.
  virtual void strain(StrainMeasure measure, Vector& per_element,
                      SparseMatrix* gradient = nullptr) const = 0;
  /// Total strain energy sum_e 1/2 V_e sum_k (s_k - 1)^2 over the singular values s_k of
  /// each element's F (the authors' "actual affordance"), in m^2 (2D) or m^3 (3D).
  virtual double totalStrainEnergy() const = 0;

  /// Markers (feature points) embedded in the model's mesh; s = Phi q (paper eq. 4).
  virtual const std::vector<EmbeddedPoint>& markers() const = 0;
  int markerCount() const { return static_cast<int>(markers().size()); }
  /// Phi = ds/dq, (d*e) x (d*n).
  virtual const SparseMatrix& markerMatrix() const = 0;
  /// Current marker positions s (d*e, m).
  Vector markerPositions() const { return markerMatrix() * positions(); }

 protected:
  ModelQuery() = default;
  ModelQuery(const ModelQuery&) = default;
  ModelQuery& operator=(const ModelQuery&) = default;
};

}  // namespace softafford
