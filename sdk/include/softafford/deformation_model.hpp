// DeformationModel: a simulated tissue mesh that can be stepped and differentiated.
//
// It is a ModelQuery (model_query.hpp: mesh, state, contacts, Jacobians, VJP, strain,
// markers), plus what changes it: step, solveStatic, reset, setState, setContacts,
// setMarkers. Controllers see only the ModelQuery; the core steps the model.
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

#include "softafford/model_query.hpp"

namespace softafford {

class DeformationModel : public ModelQuery {
 public:
  /// Declares the contact nodes driven by actions, in action order (l = nodes.size()).
  /// A contact may not be a fixed node (ConfigError). May refactorize internal matrices.
  virtual void setContacts(const NodeList& nodes) = 0;

  /// Back to the rest state with zero velocity; contacts and markers are kept.
  virtual void reset() = 0;
  /// Overwrites the state (e.g. to start from a measured configuration).
  virtual void setState(const Vector& q, const Vector& v) = 0;

  /// Advances one implicit step of timeStep(): each contact node moves by its displacement in
  /// `action` (d*l, m), then the free nodes are solved for.
  virtual SolveReport step(const Vector& action) = 0;
  /// Moves the contacts by `action` (d*l, m) and solves quasi-static equilibrium (no
  /// inertia); velocities are set to zero.
  virtual SolveReport solveStatic(const Vector& action) = 0;

  /// Optional, for `softafford check-model`, which calls it on a second instance built from
  /// the same parameters: from now on step() and solveStatic() solve to `tolerance` (m, the
  /// largest nodal change of the last iteration, or the model's nearest equivalent) with a
  /// solver that reaches it, so that finite differences of them are a reference for
  /// jacobian() whatever solver the pipeline configured. Jacobian and VJP settings stay.
  /// Returns what is now used (e.g. "newton, tolerance 1.4e-12 m, at most 200 iterations"),
  /// or "" (the default) when the model has no such setting: check-model then differences
  /// the model as configured, and says so.
  virtual std::string convergeForwardSolves(double tolerance);

  /// Optional: whether contactJacobians() is implemented (default false).
  virtual bool providesContactJacobians() const { return false; }
  /// Optional (providesContactJacobians()): at the current state and contacts, J = dq/da as
  /// jacobian(mode, J) gives it, and the contact stiffness S = dF/da, (d*l) x (d*l) in N/m,
  /// F (d*l, N) the forces the contacts apply to the tissue to hold it where it is (the
  /// Schur complement of the linearised system on the contact dofs). With S^{-1} the
  /// displacements of the contacts under given contact forces, J S^{-1} are the model's
  /// Green's functions at the contact nodes: the affordance ranking derives the Jacobian of
  /// any subset of the contacts from one call (core/src/candidate_jacobians.hpp). The default
  /// throws RuntimeFault.
  virtual SolveReport contactJacobians(JacobianMode mode, Matrix& J, Matrix& S);

  /// Embeds the markers (feature points) in this model's mesh; s = Phi q (paper eq. 4).
  void setMarkers(std::vector<EmbeddedPoint> markers);
  const std::vector<EmbeddedPoint>& markers() const final { return markers_; }
  const SparseMatrix& markerMatrix() const final { return marker_matrix_; }

 private:
  std::vector<EmbeddedPoint> markers_;
  SparseMatrix marker_matrix_;
};

}  // namespace softafford
