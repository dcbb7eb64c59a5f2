// Vector lengths tied to the pipeline's dimension (ParameterSpec::lengthInDimensions).
#include <string>
#include <vector>

#include "schema_detail.hpp"
#include "softafford/parameter_schema.hpp"

namespace softafford {

namespace schema_detail {

std::string dimensionPhrase(const ParameterSpec& spec) {
  std::vector<std::string> words;
  for (int k : spec.dimensionMultiples()) {
    if (k == ParameterSpec::kMarkersInUse) {
      words.push_back("d*markers");
    } else {
      words.push_back(k == 1 ? "d" : std::to_string(k) + "*d");
    }
  }
  return joinWords(words, " or ");
}

}  // namespace schema_detail

namespace {

/// The markers `section` uses: its `markers:` list if given, else every pipeline marker.
int markersInUse(const Value& section, int marker_count) {
  if (const Value* markers = section.find("markers"); markers && markers->isList())
    return static_cast<int>(markers->asList().size());
  return marker_count;
}

}  // namespace

void checkDimensionLengths(const ParameterSchema& schema, const Value& section, int dimension,
                           int marker_count, const std::string& plugin,
                           std::vector<Diagnostic>& out) {
  if (!section.isMap()) return;
  for (const ParameterSpec& spec : schema.specs()) {
    const Value* value = section.find(spec.name());
    if (!value) continue;
    if (spec.type() == ParameterType::Section && spec.subSchema()) {
      checkDimensionLengths(*spec.subSchema(), *value, dimension, marker_count, plugin, out);
      continue;
    }
    if (spec.dimensionMultiples().empty() || !value->isList()) continue;
    const int length = static_cast<int>(value->asList().size());
    const int markers = markersInUse(section, marker_count);
    std::vector<std::string> expected;
    bool ok = false;
    for (int k : spec.dimensionMultiples()) {
      const bool per_marker = k == ParameterSpec::kMarkersInUse;
      const int n = (per_marker ? markers : k) * dimension;
      ok = ok || length == n;
      expected.push_back(per_marker
                             ? "d*markers = " + std::to_string(dimension) + "*" +
                                   std::to_string(markers) + " = " + std::to_string(n)
                             : (k == 1 ? "d = " : std::to_string(k) + "*d = ") + std::to_string(n));
    }
    if (ok) continue;
    out.push_back(Diagnostic{value->location(), value->path(), plugin,
                             "expected " + schema_detail::joinWords(expected, " or ") +
                                 " numbers (the pipeline is " + std::to_string(dimension) +
                                 "D), got " + std::to_string(length)});
  }
}

}  // namespace softafford
