#include "softafford/feature_support.hpp"

#include <cmath>
#include <set>
#include <string>

#include "softafford/config_error.hpp"

namespace softafford {
namespace {

std::string listText(const std::vector<int>& xs) {
  std::string out = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + std::to_string(xs[i]);
  return out + "]";
}

std::string countText(int min_count, int max_count) {
  if (max_count == min_count) return std::to_string(min_count);
  if (max_count < 0) return "at least " + std::to_string(min_count);
  return std::to_string(min_count) + " to " + std::to_string(max_count);
}

}  // namespace

std::vector<int> checkFeatureMarkers(const Value& params, const std::string& key, int min_count,
                                     int max_count, int marker_count, const std::string& plugin) {
  const std::vector<int> markers = params.getIntList(key);
  const int count = static_cast<int>(markers.size());
  if (count < min_count || (max_count >= 0 && count > max_count)) {
    const bool singular = min_count == 1 && (max_count == 1 || max_count < 0);
    throw params.errorAt(key,
                         "expects " + countText(min_count, max_count) + " marker" +
                             (singular ? "" : "s") + ", got " + std::to_string(count) + " " +
                             listText(markers),
                         plugin);
  }
  std::set<int> seen;
  for (int m : markers) {
    if (m < 0 || m >= marker_count) {
      throw params.errorAt(
          key,
          "marker index " + std::to_string(m) + " is out of range: the pipeline has " +
              std::to_string(marker_count) + " marker" + (marker_count == 1 ? "" : "s") +
              (marker_count > 0 ? " (indices 0.." + std::to_string(marker_count - 1) + ")" : "") +
              " in its `markers:` list",
          plugin);
    }
    if (!seen.insert(m).second) {
      throw params.errorAt(
          key, "marker index " + std::to_string(m) + " is listed twice in " + listText(markers),
          plugin);
    }
  }
  return markers;
}

void checkFeatureDimension(const Value& params, int dimension, const std::string& plugin) {
  if (dimension != 2 && dimension != 3) {
    throw params.error("supports dimension 2 or 3, the pipeline has " + std::to_string(dimension),
                       plugin);
  }
}

Vector expandFeatureWeights(const Value& params, const std::string& key, int primary, int total,
                            double extra_weight, const std::string& plugin) {
  const Vector given = params.getVector(key);
  Vector weights(total);
  if (given.size() == 1) {
    weights.head(primary).setConstant(given[0]);
    weights.tail(total - primary).setConstant(extra_weight);
  } else if (given.size() == total) {
    weights = given;
  } else {
    std::string expected = "1";
    if (total != 1) expected += " or " + std::to_string(total);
    throw params.errorAt(key,
                         "expects " + expected + " weight" + (total == 1 ? "" : "s") +
                             " (one for all components" +
                             (total != 1 ? ", or one per component" : std::string()) + "), got " +
                             std::to_string(given.size()),
                         plugin);
  }
  for (Index i = 0; i < weights.size(); ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0.0) {
      throw params.errorAt(key,
                           "weights must be finite and >= 0, got " + std::to_string(weights[i]) +
                               " for component " + std::to_string(i),
                           plugin);
    }
  }
  return weights;
}

void checkMarkerVector(const Vector& s, int dimension, int marker_count,
                       const std::string& feature) {
  const Index expected = static_cast<Index>(dimension) * marker_count;
  if (s.size() != expected) {
    throw RuntimeFault(feature + ": marker vector has " + std::to_string(s.size()) +
                       " entries, expected d*e = " + std::to_string(expected) +
                       " (configure() was called with d = " + std::to_string(dimension) +
                       ", e = " + std::to_string(marker_count) + ")");
  }
  for (Index i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i])) {
      throw RuntimeFault(feature + ": marker " + std::to_string(i / dimension) +
                         " has a non-finite coordinate (" + std::to_string(s[i]) + ")");
    }
  }
}

void addFeatureTargetParameters(ParameterSchema& schema, const FeatureTargetKeys& keys) {
  ParameterSpec& target = schema.real("target").unit(keys.unit).optional().doc(
      "absolute target " + keys.quantity + "; when absent, target_factor times the initial " +
      keys.quantity);
  if (keys.positive) target.greaterThan(0.0);
  schema.real("target_factor")
      .defaultValue(1.0)
      .greaterThan(0.0)
      .doc("target " + keys.quantity + " as a multiple of the initial " + keys.quantity +
           (keys.factor_examples.empty() ? "" : " (" + keys.factor_examples + ")"));
}

void checkFeatureTarget(const Value& params, const FeatureTargetKeys& keys,
                        const std::string& plugin) {
  if (params.has("target") && params.getReal("target_factor") != 1.0)
    throw params.errorAt(
        "target_factor",
        "give either `target` (absolute " + keys.quantity + ") or `target_factor`, not both",
        plugin);
}

double featureTarget(const Value& params, double initial) {
  return params.has("target") ? params.getReal("target")
                              : params.getReal("target_factor") * initial;
}

}  // namespace softafford
