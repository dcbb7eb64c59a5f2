#include "softafford/strain.hpp"

namespace softafford {

const char* strainMeasureName(StrainMeasure m) {
  const std::string_view name = kStrainMeasures.name(m);
  return name.empty() ? "unknown" : name.data();  // the table's names are string literals
}

std::optional<StrainMeasure> strainMeasureFromName(const std::string& name) {
  return kStrainMeasures.find(name);
}

}  // namespace softafford
