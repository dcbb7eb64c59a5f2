// Planar (2D) reductions of the 3D laws for triangles in the plane.
//
// Plane strain: F3 = [[F, 0], [0, 1]] (no out-of-plane stretch). Plane stress: F3 =
// [[F, 0], [0, s]] with the out-of-plane stretch s solved per element so that P33 = 0, and the
// tangent condensed accordingly (exact for every law; for the linear law this is the
// classical plane-stress modulus lambda* = 2 mu lambda / (lambda + 2 mu)).
// Stresses are per unit reference volume (Pa); multiply by the thickness for 2D forces.
#pragma once

#include <Eigen/Core>

#include "fem_material.hpp"

namespace softafford::fem {

using Matrix2 = Eigen::Matrix2d;
using Matrix4 = Eigen::Matrix4d;

enum class PlaneMode { Strain, Stress };
/// The `plane` names (the schema's choice and its reading).
inline constexpr auto kPlaneModes =
    choiceTable<PlaneMode>({{"strain", PlaneMode::Strain}, {"stress", PlaneMode::Stress}});
const char* planeModeName(PlaneMode mode);  ///< "strain", "stress" (from kPlaneModes)

struct StressResponse2 {
  double energy = 0.0;                ///< Psi, Pa
  Matrix2 stress = Matrix2::Zero();   ///< in-plane block of P, Pa
  Matrix4 tangent = Matrix4::Zero();  ///< d(in-plane P)/dF, column-major vec(F)[i + 2 j]
  double out_of_plane_stretch = 1.0;  ///< F33 (1 in plane strain)
};

/// Evaluates the planar law at the 2x2 F. Returns false where the law is undefined (or the
/// plane-stress condition cannot be met); energy is then +infinity.
bool evaluateMaterial2(MaterialLaw law, const Lame& lame, PlaneMode mode, const Matrix2& F,
                       bool want_tangent, StressResponse2& out);

}  // namespace softafford::fem
