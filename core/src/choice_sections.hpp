// Choice sections: a plugin section of the pipeline written as several labelled alternatives
// and a selector, so that one key swaps the plugin (README, "Choosing between plugins"):
//
//   controller:
//     use: mpc                            # the label of the alternative that runs
//     mpc:      {plugin: mpc, horizon: 3}
//     adaptive: {plugin: adaptive, gain: 1.0}
//
// Every plugin slot of the top-level schema may be one: `model`, `world`, `sensor`,
// `controller`, `affordance.metric`, and each entry of `features` and `actuators`. Labels are
// free names (two variants of one plugin may coexist). Every alternative is validated against
// its plugin's schema; only the chosen one replaces the section and is built, so the rest of
// the core never sees a choice. `--set controller.use=adaptive` swaps on the command line.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "softafford/config_error.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_kind.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

/// One choice section as resolved.
struct ChoiceMade {
  std::string path;                 ///< the slot, e.g. "controller", "features[1]"
  std::string label;                ///< the chosen alternative
  std::vector<std::string> labels;  ///< every alternative, in file order
};

/// Validates one plugin section of `kind` in place (the registry's validateSection).
using AlternativeValidator =
    std::function<void(Value& section, PluginKind kind, std::vector<Diagnostic>& out)>;

struct ChoiceResolution {
  std::vector<ChoiceMade> choices;
  /// Slots whose choice is malformed (reported): the pipeline schema's complaints about them
  /// would only repeat the problem, so the caller drops diagnostics under these paths.
  std::vector<std::string> failed_paths;
};

/// Replaces every choice section among the plugin slots of `schema` in `root` (paths already
/// assigned) by its chosen alternative, left for the caller's schema validation, after
/// validating every other alternative with `validate`. Reports at FILE:LINE:COL: a section
/// with both `use` and `plugin`, a `use` that is not a string or names no alternative (listing
/// the labels), a choice without alternatives, an alternative that is not a map.
ChoiceResolution resolveChoiceSections(Value& root, const ParameterSchema& schema,
                                       const AlternativeValidator& validate,
                                       std::vector<Diagnostic>& out);

/// Whether a diagnostic at `path` lies under one of `paths` (the path itself, or below it).
bool underAnyPath(const std::string& path, const std::vector<std::string>& paths);

}  // namespace softafford::core
