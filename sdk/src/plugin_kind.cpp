#include "softafford/plugin_kind.hpp"

#include <array>
#include <utility>

namespace softafford {
namespace {
constexpr std::array<std::pair<PluginKind, const char*>, 7> kKindNames{{
    {PluginKind::DeformationModel, "model"},
    {PluginKind::FeatureDescriptor, "feature"},
    {PluginKind::AffordanceMetric, "affordance"},
    {PluginKind::Controller, "controller"},
    {PluginKind::SensorSource, "sensor"},
    {PluginKind::Actuator, "actuator"},
    {PluginKind::SimulatedWorld, "world"},
}};
}  // namespace

const char* pluginKindName(PluginKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return "unknown";
}

std::optional<PluginKind> pluginKindFromName(const std::string& name) {
  for (const auto& [k, n] : kKindNames)
    if (name == n) return k;
  return std::nullopt;
}

}  // namespace softafford
