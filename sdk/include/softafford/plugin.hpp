// Plugin registration: one macro per plugin library.
//
//   #include <softafford/plugin.hpp>
//   namespace {
//   std::shared_ptr<const softafford::ParameterSchema> mySchema() { ... }
//   }
//   SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, Centroid, "centroid", "1.0.0",
//                     "centroid of N markers", mySchema)
//
// The macro defines the library's single exported entry point, `softafford_plugin_v1`,
// returning a static descriptor. The plugin class must be constructible as
// `Class(const softafford::Value& params, const softafford::PluginContext& context)`, where
// `params` is the section validated against the schema with defaults filled in.
// No exception crosses the entry point: the factory catches everything and reports it in a
// PluginError.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <type_traits>

#include "softafford/actuator.hpp"
#include "softafford/affordance_metric.hpp"
#include "softafford/config_error.hpp"
#include "softafford/controller.hpp"
#include "softafford/deformation_model.hpp"
#include "softafford/feature_descriptor.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/plugin_kind.hpp"
#include "softafford/sensor_source.hpp"
#include "softafford/simulated_world.hpp"
#include "softafford/version.hpp"

namespace softafford {

/// Error reported by a factory across the C boundary.
struct PluginError {
  int is_config_error = 0;  ///< 1: a ConfigError (diagnostics below), 0: anything else
  char message[2048] = {};  ///< what() of the exception, or the first diagnostic
  /// The diagnostics of a ConfigError, owned by the plugin's heap: the host copies them
  /// before returning. Null for other errors.
  const std::vector<Diagnostic>* diagnostics = nullptr;
};

/// Static description of a plugin, returned by its entry point. Plain data: the host reads
/// abi_version and struct_size before touching anything else.
struct PluginDescriptor {
  std::uint32_t abi_version;  ///< SOFTAFFORD_ABI_VERSION the plugin was built with
  std::uint32_t struct_size;  ///< sizeof(PluginDescriptor) in the plugin's build
  const char* sdk_version;    ///< "MAJOR.MINOR.PATCH" of the SDK headers used
  const char* toolchain;      ///< SOFTAFFORD_TOOLCHAIN_TAG of the plugin's build
  const char* name;           ///< plugin name used in YAML: `plugin: NAME`
  const char* version;        ///< the plugin's own version
  const char* doc;            ///< one-line description
  int kind;                   ///< a PluginKind
  /// The parameter schema (static; valid while the library is loaded).
  const ParameterSchema* (*schema)();
  /// Creates an instance of the interface named by `kind`, returned as a pointer to that
  /// interface class (cast by the host). Returns null and fills `error` on failure.
  void* (*create)(const Value* params, const PluginContext* context, PluginError* error);
  /// Destroys an instance returned by create().
  void (*destroy)(void* instance);
};

namespace detail {
inline void copyMessage(PluginError* error, const char* text) {
  std::snprintf(error->message, sizeof(error->message), "%s", text);
}

/// The descriptor's schema callback for a schema function SchemaFn (the schema is built once).
template <auto SchemaFn>
const ParameterSchema* schemaOf() {
  static const std::shared_ptr<const ParameterSchema> kept = SchemaFn();
  return kept.get();
}

template <PluginInterface Interface, class Class>
void* createInstance(const Value* params, const PluginContext* context, PluginError* error) {
  static_assert(std::is_base_of_v<Interface, Class>, "plugin class must implement Interface");
  try {
    Interface* instance = new Class(*params, *context);
    return static_cast<void*>(instance);
  } catch (const ConfigError& e) {
    error->is_config_error = 1;
    copyMessage(error, e.what());
    // Kept alive until the next create() on this thread; the host copies it at once.
    thread_local std::vector<Diagnostic> kept;
    kept = e.diagnostics();
    error->diagnostics = &kept;
  } catch (const std::exception& e) {
    copyMessage(error, e.what());
  } catch (...) {
    copyMessage(error, "unknown exception from plugin factory");
  }
  return nullptr;
}

template <PluginInterface Interface>
void destroyInstance(void* instance) {
  delete static_cast<Interface*>(instance);
}
}  // namespace detail
}  // namespace softafford

#if defined(__GNUC__)
#define SOFTAFFORD_EXPORT extern "C" __attribute__((visibility("default")))
#else
#define SOFTAFFORD_EXPORT extern "C"
#endif

/// Defines the plugin library's entry point. INTERFACE is the SDK interface class, CLASS the
/// implementation, NAME the YAML name, VERSION the plugin's version string, DOC one line,
/// SCHEMA_FN a function returning std::shared_ptr<const softafford::ParameterSchema>, by any
/// name (`schema` too), qualified or not. INTERFACE must be a kind's interface (a row of
/// plugin_kind.hpp's table): another class is a compile error.
#define SOFTAFFORD_PLUGIN(INTERFACE, CLASS, NAME, VERSION, DOC, SCHEMA_FN)         \
  SOFTAFFORD_EXPORT const ::softafford::PluginDescriptor* softafford_plugin_v1() { \
    static const ::softafford::PluginDescriptor softafford_descriptor{             \
        SOFTAFFORD_ABI_VERSION,                                                    \
        static_cast<std::uint32_t>(sizeof(::softafford::PluginDescriptor)),        \
        SOFTAFFORD_SDK_VERSION_STRING,                                             \
        SOFTAFFORD_TOOLCHAIN_TAG,                                                  \
        NAME,                                                                      \
        VERSION,                                                                   \
        DOC,                                                                       \
        static_cast<int>(::softafford::pluginKindOf<INTERFACE>),                   \
        &::softafford::detail::schemaOf<&SCHEMA_FN>,                               \
        &::softafford::detail::createInstance<INTERFACE, CLASS>,                   \
        &::softafford::detail::destroyInstance<INTERFACE>};                        \
    return &softafford_descriptor;                                                 \
  }
