// Shared helpers for the feature tests: validated parameter sections with YAML-like source
// locations, random marker configurations.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "softafford/config_error.hpp"
#include "softafford/feature_descriptor.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"

namespace softafford::test {

/// The file name used in the locations of hand-built sections.
inline const char* kPipelineFile = "pipeline.yaml";

/// A located value: as if written at pipeline.yaml:LINE:COL.
inline SourceLocation at(int line, int column = 5) {
  return {kPipelineFile, line, column};
}

/// A feature section at `features[index]` (line 20 + index), validated against `schema`:
/// defaults filled in, paths assigned. Fails the test on validation diagnostics.
inline Value featureSection(const ParameterSchema& schema, Value::MapEntries entries, int index = 0,
                            const std::string& base_dir = {}) {
  Value section = Value::map(std::move(entries), at(20 + index, 5));
  section.assignPaths("features[" + std::to_string(index) + "]");
  std::vector<Diagnostic> diagnostics;
  schema.validate(section, "feature", diagnostics, base_dir);
  for (const auto& d : diagnostics) ADD_FAILURE() << d.str();
  return section;
}

inline PluginContext contextFor(const std::string& plugin) {
  PluginContext context;
  context.plugin_name = plugin;
  return context;
}

/// kappa* of `feature` for the reference markers s0: setReference(s0), then target().
inline Vector targetAt(FeatureDescriptor& feature, const Vector& s0) {
  feature.setReference(s0);
  return feature.target();
}

/// Random marker vector: e markers in a 0.1 m box, d coordinates each.
inline Vector randomMarkers(std::mt19937& rng, int dimension, int markers) {
  std::uniform_real_distribution<double> coordinate(-0.05, 0.05);
  Vector s(dimension * markers);
  for (Index i = 0; i < s.size(); ++i) s[i] = coordinate(rng);
  return s;
}

/// The message of the ConfigError thrown by `f`, or a test failure.
template <class F>
std::string configErrorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected ConfigError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected ConfigError, nothing thrown";
  return {};
}

/// The message of the RuntimeFault thrown by `f`, or a test failure.
template <class F>
std::string runtimeFaultOf(F&& f) {
  try {
    f();
  } catch (const RuntimeFault& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected RuntimeFault, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected RuntimeFault, nothing thrown";
  return {};
}

}  // namespace softafford::test
