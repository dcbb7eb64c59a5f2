// The isotropic elastic material every deformation model plugin reads: one schema, one set
// of bounds, one set of defaults.
//
//   addMaterialParameters(schema);                        // youngs_modulus, poisson_ratio, ...
//   const IsotropicMaterial m = readMaterialParameters(params);   // after validation
#pragma once

#include "softafford/parameter_schema.hpp"
#include "softafford/value.hpp"

namespace softafford {

/// An isotropic linear-elastic material (SI units). The defaults are the schema's defaults.
struct IsotropicMaterial {
  double youngs_modulus = 1e4;  ///< E, Pa; > 0
  double poisson_ratio = 0.4;   ///< nu, dimensionless; -1 < nu < 0.5
  double density = 1000.0;      ///< kg/m^3; > 0
  double thickness = 1.0;       ///< m, > 0; triangle meshes only (element volume = area * it)

  /// Shear modulus mu = E / (2 (1 + nu)), Pa.
  double mu() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  /// Lame's first parameter lambda = E nu / ((1 + nu)(1 - 2 nu)), Pa (3D and plane strain);
  /// negative for nu < 0.
  double lambda() const {
    return youngs_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
  }
  /// True when every field is within the bounds below (NaN is never within them).
  bool withinBounds() const;
};

/// The bounds, as a phrase for messages: "E > 0, -1 < nu < 0.5, density > 0, thickness > 0".
/// -1 < nu < 0.5 is where the isotropic law is stable (mu > 0 and bulk modulus
/// K = E / (3 (1 - 2 nu)) > 0); a mass density is positive (a body without inertia is
/// a quasi-static model, not a density of 0).
extern const char* const kMaterialBounds;

/// Declares youngs_modulus (Pa), poisson_ratio, density (kg/m^3) and thickness (m), in this
/// order, with IsotropicMaterial's defaults and the bounds above.
void addMaterialParameters(ParameterSchema& schema);

/// Reads the four keys of a section validated against a schema with addMaterialParameters.
IsotropicMaterial readMaterialParameters(const Value& params);

}  // namespace softafford
