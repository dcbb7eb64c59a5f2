// Per-element strain measures shared by models, worlds and controllers.
#pragma once

#include <optional>
#include <string>

#include "softafford/choice_table.hpp"

namespace softafford {

/// Scalar strain per element, from the deformation gradient F (for triangles in 3D, F is the
/// 3x2 map from the element's rest plane). All are 1 (area_ratio, max_stretch) or 0 (green)
/// at rest.
enum class StrainMeasure {
  AreaRatio,   ///< det F: area (2D) or volume (3D) ratio; the authors' measure, limit 1.4
  MaxStretch,  ///< largest singular value of F
  Green,       ///< largest eigenvalue of E = (F^T F - I) / 2
};

/// The names of the measures, for a schema choice (ParameterSchema::choice) and its reading.
inline constexpr auto kStrainMeasures = choiceTable<StrainMeasure>({
    {"area_ratio", StrainMeasure::AreaRatio},
    {"max_stretch", StrainMeasure::MaxStretch},
    {"green", StrainMeasure::Green},
});
/// "area_ratio", "max_stretch", "green"; and back (by kStrainMeasures).
const char* strainMeasureName(StrainMeasure m);
std::optional<StrainMeasure> strainMeasureFromName(const std::string& name);

/// Bounds on a strain measure over every element: min <= strain_e <= max.
struct StrainLimit {
  StrainMeasure measure = StrainMeasure::AreaRatio;
  double min = 0.0;
  double max = 1.4;
};

}  // namespace softafford
