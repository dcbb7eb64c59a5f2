#include "softafford/strain.hpp"

namespace softafford {

const char* strainMeasureName(StrainMeasure m) {
  switch (m) {
    case StrainMeasure::AreaRatio:
      return "area_ratio";
    case StrainMeasure::MaxStretch:
      return "max_stretch";
    case StrainMeasure::Green:
      return "green";
  }
  return "unknown";
}

std::optional<StrainMeasure> strainMeasureFromName(const std::string& name) {
  for (StrainMeasure m :
       {StrainMeasure::AreaRatio, StrainMeasure::MaxStretch, StrainMeasure::Green})
    if (name == strainMeasureName(m)) return m;
  return std::nullopt;
}

}  // namespace softafford
