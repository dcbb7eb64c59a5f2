// The elastic part of the FEM model: linear simplex elements (planar triangles, tetrahedra)
// with a constant deformation gradient each, the strain energy, its gradient (internal
// forces) and its Hessian (tangent stiffness), assembled per element.
//
// Units: positions in m; energies in J (2D: per the element volume area * thickness);
// forces in N; stiffness in N/m. Vectors are node-major (types.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "fem_material.hpp"
#include "fem_planar.hpp"
#include "softafford/material_parameters.hpp"
#include "softafford/mesh.hpp"
#include "softafford/strain.hpp"
#include "softafford/types.hpp"

namespace softafford::fem {

using Triplet = Eigen::Triplet<double>;

/// E, nu, density, thickness (planar triangles only) from the SDK's IsotropicMaterial, and
/// the law.
struct ElasticParameters : IsotropicMaterial {
  MaterialLaw law = MaterialLaw::NeoHookean;
  PlaneMode plane = PlaneMode::Strain;
};

/// Result of one evaluation of the elastic energy.
struct ElasticEvaluation {
  double energy = 0.0;       ///< J; +infinity if some element is inadmissible
  bool admissible = true;    ///< false if a law is undefined at some element (e.g. J <= 0)
  int bad_element = -1;      ///< first inadmissible element
  double force_scale = 0.0;  ///< norm of the per-DoF sums of |element force| (round-off scale)
};

class ElasticSystem {
 public:
  /// Throws std::invalid_argument for a surface mesh, a degenerate or inverted element, or
  /// non-physical parameters.
  ElasticSystem(const Mesh& mesh, const ElasticParameters& parameters);

  int dimension() const { return dimension_; }
  int dofCount() const { return dimension_ * node_count_; }
  int elementCount() const { return static_cast<int>(volumes_.size()); }
  const ElasticParameters& parameters() const { return parameters_; }
  const Lame& lame() const { return lame_; }
  /// Lumped nodal masses (kg), one per node: density * volume / (d + 1) per element.
  const Vector& nodalMass() const { return nodal_mass_; }
  /// Rest volume of element e: tet volume (m^3), or triangle area * thickness (m^3).
  double elementVolume(int e) const { return volumes_[e]; }
  /// Rest measure (area in 2D, volume in 3D) of element e, m^2 or m^3.
  double elementMeasure(int e) const;
  /// Round-off of stored positions, m: eps * max |X|. Positions are absolute, so no state is
  /// known more precisely than this.
  double positionRoundoff() const { return position_roundoff_; }
  /// Force noise (N, 2-norm over DoFs) that a position error of positionRoundoff() causes
  /// through the elastic stiffness: the floor below which no residual can be driven.
  double roundoffForce() const { return roundoff_force_; }
  /// Absolute round-off of the elastic energy, J: the laws evaluate terms of size ~modulus
  /// per unit volume that cancel to O(strain^2) near rest (e.g. I1 - 3 - 2 ln J).
  double energyRoundoff() const { return energy_roundoff_; }

  /// Energy (and, if not null, the gradient dE/dq of size d*n and the Hessian triplets).
  ElasticEvaluation evaluate(const Vector& q, Vector* gradient,
                             std::vector<Triplet>* hessian) const;

  /// Deformation gradient of element e at q: d x d (Eigen::MatrixXd).
  Eigen::MatrixXd deformationGradient(const Vector& q, int e) const;
  /// Strain measure per element; the gradient (elements x d*n) if not null.
  void strain(const Vector& q, StrainMeasure measure, Vector& per_element,
              SparseMatrix* gradient) const;
  /// sum_e 1/2 A_e sum_k (s_k - 1)^2 over the singular values of F (rest area A_e in 2D,
  /// rest volume in 3D).
  double totalStrainEnergy(const Vector& q) const;

 private:
  template <int D>
  ElasticEvaluation evaluateDim(const Vector& q, Vector* gradient,
                                std::vector<Triplet>* hessian) const;

  int dimension_ = 2;
  int node_count_ = 0;
  ElasticParameters parameters_;
  Lame lame_;
  Vector rest_;                  // rest positions X: F = I + sum_a (x_a - X_a) b_a^T
  Eigen::MatrixXi elements_;     // rows: d + 1 node indices
  std::vector<double> volumes_;  // rest volume (with thickness in 2D)
  // Shape-function gradients b_a (rows; top-left (d + 1) x d block used): F = sum_a x_a b_a^T.
  std::vector<Eigen::Matrix<double, 4, 3>> shape_gradients_;
  Vector nodal_mass_;
  double position_roundoff_ = 0.0;
  double roundoff_force_ = 0.0;
  double energy_roundoff_ = 0.0;
};

}  // namespace softafford::fem
