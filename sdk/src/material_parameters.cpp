#include "softafford/material_parameters.hpp"

namespace softafford {

const char* const kMaterialBounds = "E > 0, -1 < nu < 0.5, density > 0, thickness > 0";

bool IsotropicMaterial::withinBounds() const {
  return youngs_modulus > 0.0 && poisson_ratio > -1.0 && poisson_ratio < 0.5 && density > 0.0 &&
         thickness > 0.0;
}

void addMaterialParameters(ParameterSchema& schema) {
  const IsotropicMaterial defaults;
  schema.real("youngs_modulus")
      .unit("Pa")
      .defaultValue(defaults.youngs_modulus)
      .greaterThan(0)
      .doc("Young's modulus E");
  schema.real("poisson_ratio")
      .defaultValue(defaults.poisson_ratio)
      .greaterThan(-1)
      .lessThan(0.5)
      .doc(
          "Poisson's ratio nu (-1 < nu < 0.5: shear and bulk moduli positive); Lame parameters of "
          "3D / plane strain");
  schema.real("density")
      .unit("kg/m^3")
      .defaultValue(defaults.density)
      .greaterThan(0)
      .doc(
          "mass density; lumped masses density * measure / nodes per element (times thickness "
          "for triangles)");
  schema.real("thickness")
      .unit("m")
      .defaultValue(defaults.thickness)
      .greaterThan(0)
      .doc(
          "thickness of triangle meshes: element volume = area * thickness, scaling masses and "
          "energies (1 m reproduces the authors' 2D set-up)");
}

IsotropicMaterial readMaterialParameters(const Value& params) {
  IsotropicMaterial m;
  m.youngs_modulus = params.getReal("youngs_modulus");
  m.poisson_ratio = params.getReal("poisson_ratio");
  m.density = params.getReal("density");
  m.thickness = params.getReal("thickness");
  return m;
}

}  // namespace softafford
