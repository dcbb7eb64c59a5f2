// Helpers for writing FeatureDescriptor plugins: marker selection, weights, marker access.
//
// A feature's YAML section names the markers it uses by their position in the pipeline's
// `markers:` list (0-based) and gives weights for its components:
//
//   features:
//     - plugin: distance
//       markers: [0, 1]      # pipeline markers 0 and 1
//       weights: 2.0         # one value for the feature's main components, or one per component
//
// These helpers do the checks every feature needs in configure() and throw ConfigError
// anchored at the offending key, naming the plugin, e.g.
//   `pipe.yaml:14:16: error: features[1].markers (distance): expects 2 markers, got 3`.
#pragma once

#include <string>
#include <vector>

#include "softafford/parameter_schema.hpp"
#include "softafford/types.hpp"
#include "softafford/value.hpp"

namespace softafford {

/// Reads the IntList `params[key]` and checks it against the pipeline's `marker_count`:
/// between `min_count` and `max_count` entries (max_count < 0: no upper bound), each index in
/// [0, marker_count), no index twice. Throws ConfigError at `params[key]` naming `plugin`.
std::vector<int> checkFeatureMarkers(const Value& params, const std::string& key, int min_count,
                                     int max_count, int marker_count, const std::string& plugin);

/// Checks that `dimension` is 2 or 3; otherwise throws ConfigError at `params` naming `plugin`.
void checkFeatureDimension(const Value& params, int dimension, const std::string& plugin);

/// The diagonal of Q for a feature with `total` components, the first `primary` of which are
/// its main components and the rest extra ones (e.g. length-keeping terms):
/// - `params[key]` with one entry w: the main components get w, the extra ones `extra_weight`;
/// - `params[key]` with `total` entries: used as given (extra_weight is ignored).
/// Any other size, a negative or a non-finite entry throws ConfigError at `params[key]`.
Vector expandFeatureWeights(const Value& params, const std::string& key, int primary, int total,
                            double extra_weight, const std::string& plugin);

/// A feature's scalar target given as `target` (absolute) or as `target_factor` (a multiple
/// of the value in the initial state), as the distance feature and the example feature do.
struct FeatureTargetKeys {
  std::string quantity;         ///< what the target is, for docs and messages: "distance"
  std::string unit;             ///< unit of `target`: "m"
  bool positive = false;        ///< `target` must be > 0 (otherwise any finite number)
  std::string factor_examples;  ///< appended to target_factor's doc: "1.05 stretch"
};

/// Declares `target` (optional) and `target_factor` (default 1, > 0) in `schema`.
void addFeatureTargetParameters(ParameterSchema& schema, const FeatureTargetKeys& keys);

/// Throws ConfigError at `target_factor` when `target` is given with a target_factor other
/// than 1: the two are alternatives.
void checkFeatureTarget(const Value& params, const FeatureTargetKeys& keys,
                        const std::string& plugin);

/// The target: `target` if given, else target_factor * `initial` (the value at s0).
double featureTarget(const Value& params, double initial);

/// Position (d entries, m) of pipeline marker `marker` in the stacked marker vector s.
inline auto markerPosition(const Vector& s, int dimension, int marker) {
  return s.segment(static_cast<Index>(dimension) * marker, dimension);
}

/// Throws RuntimeFault unless s has d*e entries, all finite. `feature` names the caller.
void checkMarkerVector(const Vector& s, int dimension, int marker_count,
                       const std::string& feature);

}  // namespace softafford
