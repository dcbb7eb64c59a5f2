#include "model_against.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "arguments.hpp"
#include "model_comparison.hpp"
#include "pipeline_config.hpp"

namespace softafford::cli {
namespace {

Vector parseDisplacement(const std::optional<std::string>& text, int d) {
  Vector u = Vector::Zero(d);
  if (!text) {
    u[0] = 0.025;
    return u;
  }
  std::stringstream stream(*text);
  std::string part;
  int k = 0;
  while (std::getline(stream, part, ',')) {
    if (k >= d) throw UsageError("--displacement has more than " + std::to_string(d) + " numbers");
    try {
      std::size_t used = 0;
      u[k++] = std::stod(part, &used);
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw UsageError("--displacement: '" + part + "' is not a number");
    }
  }
  if (k != d) throw UsageError("--displacement needs " + std::to_string(d) + " numbers (m)");
  return u;
}

/// The model section restricted to the keys the reference plugin declares.
Value referenceSection(core::PluginRegistry& registry, const Value& model_section,
                       const std::string& plugin) {
  auto library = registry.load(plugin);
  Value section = Value::map({}, model_section.location());
  section.set("plugin", Value::string(plugin, model_section.location()));
  for (const auto& [key, value] : model_section.asMap())
    if (key != "plugin" && library->schema().find(key)) section.set(key, value);
  section.assignPaths("against");
  std::vector<Diagnostic> problems;
  registry.validateSection(section, PluginKind::DeformationModel, problems, {});
  if (!problems.empty()) throw ConfigError(problems);
  return section;
}

}  // namespace

bool compareAgainst(core::PluginRegistry& registry, const Value& model_section,
                    DeformationModel& model, const std::string& reference_plugin,
                    const std::optional<std::string>& displacement, const std::string& dir,
                    core::JsonWriter& json) {
  const Value section = referenceSection(registry, model_section, reference_plugin);
  auto reference = registry.create<DeformationModel>(section, PluginKind::DeformationModel);
  const int d = model.dimension(), l = model.contactCount();
  const Vector per_contact = parseDisplacement(displacement, d);
  Vector action(d * l);
  for (int j = 0; j < l; ++j) action.segment(d * j, d) = per_contact;

  model.reset();
  const core::ModelComparison c =
      core::compareStaticResponse(model, *reference, model.contactNodes(), action);
  core::writeNmseCsv(c, model.mesh(), (std::filesystem::path(dir) / "nmse.csv").string());

  json.key("against").beginObject();
  json.field("plugin", reference_plugin);
  json.key("displacement_m").beginArray();
  for (int k = 0; k < d; ++k) json.value(per_contact[k]);
  json.endArray();
  json.field("normalised_by", "mean squared reference displacement over the non-fixed nodes (m^2)");
  json.field("normaliser_m2", c.normaliser);
  json.field("nmse_mean", c.nmse_mean).field("nmse_max", c.nmse_max);
  json.field("nmse_max_node", c.nmse_max_node).field("relative_l2", c.relative_l2);
  json.field("max_displacement_model_m", c.max_displacement_model);
  json.field("max_displacement_reference_m", c.max_displacement_reference);
  json.field("model_converged", c.model_report.converged);
  json.field("reference_converged", c.reference_report.converged);
  json.endObject();
  std::printf(
      "against %s: nmse_mean %.4g, nmse_max %.4g (node %d), max |u| %.4g m (model) vs "
      "%.4g m (%s)\n",
      reference_plugin.c_str(), c.nmse_mean, c.nmse_max, c.nmse_max_node, c.max_displacement_model,
      c.max_displacement_reference, reference_plugin.c_str());
  return c.converged();
}

}  // namespace softafford::cli
