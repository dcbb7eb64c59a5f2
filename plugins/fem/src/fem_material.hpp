// Hyperelastic (and linear) constitutive laws of the FEM model, in 3D.
//
// Every law is an energy density Psi(F) (J/m^3 = Pa) of the 3x3 deformation gradient F. The
// first Piola-Kirchhoff stress is P = dPsi/dF (Pa) and the tangent C = dP/dF (Pa) is a 9x9
// matrix acting on F stacked column-major: vec(F)[i + 3 j] = F(i, j).
// Planar (plane strain / plane stress) laws are reductions of these (fem_planar.hpp).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "softafford/choice_table.hpp"
#include "softafford/material_parameters.hpp"

namespace softafford::fem {

using Matrix3 = Eigen::Matrix3d;
using Matrix9 = Eigen::Matrix<double, 9, 9>;

enum class MaterialLaw {
  /// Psi = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2 (Bonet & Wood), J = det F > 0.
  NeoHookean,
  /// Psi = mu/2 (J^(-2/3) I1 - 3) + kappa/4 (J^2 - 1 - 2 ln J), kappa = lambda + 2 mu / 3:
  /// the isochoric/volumetric split of the deal.II code-gallery Cook membrane.
  NeoHookeanIsochoric,
  /// Psi = mu |F - R|^2 + lambda/2 (tr(R^T F) - 3)^2, R the rotation of the polar
  /// decomposition F = R S (corotated linear elasticity, exact tangent including dR/dF).
  Corotational,
  /// Psi = mu |eps|^2 + lambda/2 (tr eps)^2, eps = (F + F^T)/2 - I (small strain).
  Linear,
};

/// The `material` names of the laws (the schema's choice and its reading).
inline constexpr auto kMaterialLaws = choiceTable<MaterialLaw>({
    {"neo_hookean", MaterialLaw::NeoHookean},
    {"neo_hookean_isochoric", MaterialLaw::NeoHookeanIsochoric},
    {"corotational", MaterialLaw::Corotational},
    {"linear", MaterialLaw::Linear},
});
/// "neo_hookean", "neo_hookean_isochoric", "corotational", "linear" (from kMaterialLaws).
const char* materialLawName(MaterialLaw law);
std::optional<MaterialLaw> materialLawFromName(const std::string& name);

/// Lame parameters (Pa).
struct Lame {
  double mu = 0.0;
  double lambda = 0.0;
  /// From Young's modulus E (Pa) and Poisson's ratio nu (-1 < nu < 0.5).
  static Lame fromYoungPoisson(double youngs_modulus, double poisson_ratio);
};

/// Energy density, stress and (optionally) tangent at one deformation gradient.
struct StressResponse3 {
  double energy = 0.0;                ///< Psi, Pa
  Matrix3 stress = Matrix3::Zero();   ///< P, Pa
  Matrix9 tangent = Matrix9::Zero();  ///< dP/dF, Pa (filled only when asked for)
};

/// Evaluates `law` at F. Returns false where the law is undefined (J <= 0 for the
/// neo-Hookean laws; a degenerate polar decomposition for the corotational law): the
/// energy is then +infinity and the caller must treat the state as inadmissible.
bool evaluateMaterial3(MaterialLaw law, const Lame& lame, const Matrix3& F, bool want_tangent,
                       StressResponse3& out);

}  // namespace softafford::fem
