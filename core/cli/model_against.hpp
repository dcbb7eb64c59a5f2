// `check-model --against PLUGIN`: the pipeline's model against another model plugin on the
// same mesh, material and boundary (paper Fig. 6a).
#pragma once

#include <optional>
#include <string>

#include "json_writer.hpp"
#include "plugin_registry.hpp"
#include "softafford/deformation_model.hpp"

namespace softafford::cli {

/// Builds `reference_plugin` from the keys of the pipeline's model section that it declares
/// (mesh, fixed, material, ...), drives both models by `displacement` (d numbers, m, applied
/// to every contact; default [0.025, 0, (0)] as in the paper) to equilibrium, writes
/// DIR/nmse.csv and adds an "against" object to `json`. Returns false if a solve failed.
bool compareAgainst(core::PluginRegistry& registry, const Value& model_section,
                    DeformationModel& model, const std::string& reference_plugin,
                    const std::optional<std::string>& displacement, const std::string& dir,
                    core::JsonWriter& json);

}  // namespace softafford::cli
