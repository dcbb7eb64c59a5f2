// The kinds of plugin, one per SDK interface class, listed in ONE table.
//
// SOFTAFFORD_PLUGIN_KINDS(X) calls X(INTERFACE, ID, NAME) once per kind:
//   INTERFACE  the interface class in namespace softafford (declared in its own header)
//   ID         the number stored in a plugin's descriptor (never reuse or renumber one)
//   NAME       the word used in messages, `softafford plugins` and its JSON ("model", ...)
// Everything kind-related is generated from it: the PluginKind enum, the forward declarations
// of the interfaces, pluginKindOf<Interface>, the names, the loader's check of a descriptor's
// kind, SOFTAFFORD_PLUGIN's kind and PluginFactory's typed create<Interface>() (one virtual
// per kind, plugin_context.hpp). Adding a kind is one row here plus the interface's header
// (and a bump of SOFTAFFORD_ABI_VERSION: PluginFactory's virtual table changes).
#pragma once

#include <optional>
#include <string>

#define SOFTAFFORD_PLUGIN_KINDS(X)     \
  X(DeformationModel, 1, "model")      \
  X(FeatureDescriptor, 2, "feature")   \
  X(AffordanceMetric, 3, "affordance") \
  X(Controller, 4, "controller")       \
  X(SensorSource, 5, "sensor")         \
  X(Actuator, 6, "actuator")           \
  X(SimulatedWorld, 7, "world") /* a SensorSource and an Actuator at once */

namespace softafford {

#define SOFTAFFORD_DETAIL_DECLARE_INTERFACE(INTERFACE, ID, NAME) class INTERFACE;
SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_DETAIL_DECLARE_INTERFACE)
#undef SOFTAFFORD_DETAIL_DECLARE_INTERFACE

enum class PluginKind : int {
#define SOFTAFFORD_DETAIL_KIND_ENUM(INTERFACE, ID, NAME) INTERFACE = ID,
  SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_DETAIL_KIND_ENUM)
#undef SOFTAFFORD_DETAIL_KIND_ENUM
};

/// PluginKindOf<I>::value is the kind whose interface is I; undefined for any other class.
template <class Interface>
struct PluginKindOf;
#define SOFTAFFORD_DETAIL_KIND_OF(INTERFACE, ID, NAME)         \
  template <>                                                  \
  struct PluginKindOf<INTERFACE> {                             \
    static constexpr PluginKind value = PluginKind::INTERFACE; \
  };
SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_DETAIL_KIND_OF)
#undef SOFTAFFORD_DETAIL_KIND_OF

/// A class that is the interface of a plugin kind (a row of SOFTAFFORD_PLUGIN_KINDS).
template <class T>
concept PluginInterface = requires {
  PluginKindOf<T>::value;
};

/// The kind of interface class I: pluginKindOf<Controller> == PluginKind::Controller.
template <PluginInterface Interface>
inline constexpr PluginKind pluginKindOf = PluginKindOf<Interface>::value;

/// A tag type selecting one kind's overload (PluginFactory::createPlugin).
template <PluginInterface Interface>
struct PluginKindTag {};

/// Every kind, in table order.
inline constexpr PluginKind kPluginKinds[] = {
#define SOFTAFFORD_DETAIL_KIND_LIST(INTERFACE, ID, NAME) PluginKind::INTERFACE,
    SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_DETAIL_KIND_LIST)
#undef SOFTAFFORD_DETAIL_KIND_LIST
};

/// NAME of the table ("model", "feature", ...); "unknown" for a value not in it.
const char* pluginKindName(PluginKind kind);
std::optional<PluginKind> pluginKindFromName(const std::string& name);
/// True if `value` is the ID of a kind in the table (the loader checks a descriptor's kind).
bool isPluginKind(int value);

}  // namespace softafford
