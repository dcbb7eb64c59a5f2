// Builds the PD constraint groups and lumped masses of a mesh (paper Sec. III-B; physics.md 1).
//   - planar triangles: F = D_s D_m^{-1} (2x2);
//   - tetrahedra: F (3x3);
//   - triangles in 3D: F (3x2) from the rest-plane orthonormal basis;
//   - bending hinges on interior edges of surfaces (ShapeOp cot-weight stencil).
#pragma once

#include <vector>

#include "constraint_group.hpp"
#include "pd_settings.hpp"
#include "softafford/mesh.hpp"

namespace softafford::pd {

/// Per-element linear map F_e = X_e^T G_e and rest measure (for strain measures).
struct ElementShapes {
  int cols = 2;                 ///< K
  std::vector<double> G;        ///< elements * NN * K, NN x K column-major
  std::vector<double> measure;  ///< rest area (m^2) or volume (m^3)
};

struct MeshConstraints {
  std::vector<ConstraintGroup> groups;
  Vector node_mass;  ///< kg per node
  ElementShapes shapes;
};

/// Throws MeshError for degenerate elements.
MeshConstraints buildMeshConstraints(const Mesh& mesh, const MaterialSettings& material);

/// The cot-weight stencil c of the hinge (x0, x1 = edge; x2, x3 = opposite vertices):
/// sum_k c_k x_k vanishes for any planar, affine configuration of the rest hinge.
Eigen::Vector4d hingeStencil(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                             const Eigen::Vector3d& x2, const Eigen::Vector3d& x3);

}  // namespace softafford::pd
