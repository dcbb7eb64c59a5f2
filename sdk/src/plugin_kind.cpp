#include "softafford/plugin_kind.hpp"

#include <utility>

namespace softafford {
namespace {
constexpr std::pair<PluginKind, const char*> kKindNames[] = {
#define SOFTAFFORD_DETAIL_KIND_NAME(INTERFACE, ID, NAME) {PluginKind::INTERFACE, NAME},
    SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_DETAIL_KIND_NAME)
#undef SOFTAFFORD_DETAIL_KIND_NAME
};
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

bool isPluginKind(int value) {
  for (const auto& [k, name] : kKindNames)
    if (static_cast<int>(k) == value) return true;
  return false;
}

}  // namespace softafford
