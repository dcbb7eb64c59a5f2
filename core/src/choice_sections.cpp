#include "choice_sections.hpp"

#include <algorithm>

namespace softafford::core {
namespace {

constexpr const char* kSelector = "use";

std::string joined(const std::vector<std::string>& labels) {
  std::string out;
  for (const auto& label : labels) out += (out.empty() ? "" : ", ") + label;
  return out;
}

void report(std::vector<Diagnostic>& out, const ConfigError& e) {
  out.insert(out.end(), e.diagnostics().begin(), e.diagnostics().end());
}

/// Resolves `slot` if it is a choice section (a map with `use`); anything else is left alone.
void resolveSlot(Value& slot, PluginKind kind, const AlternativeValidator& validate,
                 ChoiceResolution& result, std::vector<Diagnostic>& out) {
  if (!slot.isMap() || !slot.find(kSelector)) return;
  const std::string path = slot.path();
  const Value& use = *slot.find(kSelector);
  std::vector<std::string> labels;
  for (const auto& [key, alternative] : slot.asMap())
    if (key != kSelector && key != "plugin") labels.push_back(key);

  bool malformed = false;
  if (slot.find("plugin")) {
    report(out, slot.errorAt("plugin",
                             "a choice section picks one of its alternatives with `use`; it "
                             "cannot also name a plugin (write `plugin:` inside each "
                             "alternative, or drop `use`)",
                             "pipeline"));
    malformed = true;
  }
  std::string chosen;
  if (labels.empty()) {
    report(out, slot.errorAt(kSelector,
                             "a choice section needs alternatives beside `use`, each a plugin "
                             "section under a label, e.g. `mpc: {plugin: mpc}`",
                             "pipeline"));
    malformed = true;
  } else if (!use.isString() || use.asString().empty()) {
    report(out, use.error("expected the label of one alternative (one of: " + joined(labels) +
                              "), got " + use.describe(),
                          "pipeline"));
    malformed = true;
  } else if (std::find(labels.begin(), labels.end(), use.asString()) == labels.end()) {
    std::string message =
        "`use: " + use.asString() +
        "` names no alternative of this section; its alternatives are: " + joined(labels);
    const std::string guess = closestMatch(use.asString(), labels);
    if (!guess.empty()) message += " (did you mean '" + guess + "'?)";
    report(out, use.error(message, "pipeline"));
    malformed = true;
  } else if (!malformed) {
    chosen = use.asString();
  }

  // Every alternative but the chosen one is validated here; the chosen one by the caller,
  // once it stands in the slot (so its problems are reported once).
  for (auto& [label, alternative] : slot.asMap()) {
    if (label == kSelector || label == "plugin" || label == chosen) continue;
    if (!alternative.isMap()) {
      out.push_back({alternative.location(), alternative.path(), "pipeline",
                     "`" + label + "` in a choice section is an alternative: expected a " +
                         pluginKindName(kind) + " plugin section {plugin: NAME, ...}, got " +
                         alternative.describe() +
                         " (a parameter of an alternative goes inside it: " + path + ".LABEL." +
                         label + ")"});
      continue;
    }
    validate(alternative, kind, out);
  }
  if (malformed) {
    result.failed_paths.push_back(path);
    return;
  }
  result.choices.push_back({path, chosen, labels});
  Value picked = std::move(*slot.find(chosen));
  slot = std::move(picked);
}

void resolveIn(Value& map, const ParameterSchema& schema, const AlternativeValidator& validate,
               ChoiceResolution& result, std::vector<Diagnostic>& out) {
  if (!map.isMap()) return;
  for (const ParameterSpec& spec : schema.specs()) {
    Value* slot = map.find(spec.name());
    if (!slot) continue;
    if (spec.type() == ParameterType::Plugin && spec.pluginKind()) {
      resolveSlot(*slot, *spec.pluginKind(), validate, result, out);
    } else if (spec.type() == ParameterType::PluginList && spec.pluginKind() && slot->isList()) {
      for (Value& entry : slot->asList())
        resolveSlot(entry, *spec.pluginKind(), validate, result, out);
    } else if (spec.type() == ParameterType::Section && spec.subSchema()) {
      resolveIn(*slot, *spec.subSchema(), validate, result, out);  // affordance.metric
    }
  }
}

}  // namespace

ChoiceResolution resolveChoiceSections(Value& root, const ParameterSchema& schema,
                                       const AlternativeValidator& validate,
                                       std::vector<Diagnostic>& out) {
  ChoiceResolution result;
  resolveIn(root, schema, validate, result, out);
  return result;
}

bool underAnyPath(const std::string& path, const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    if (path.compare(0, p.size(), p) != 0) continue;
    if (path.size() == p.size() || path[p.size()] == '.' || path[p.size()] == '[') return true;
  }
  return false;
}

}  // namespace softafford::core
