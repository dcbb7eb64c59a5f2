// SoftAfford SDK version and plugin ABI version.
#pragma once

#define SOFTAFFORD_SDK_VERSION_MAJOR 0
#define SOFTAFFORD_SDK_VERSION_MINOR 1
#define SOFTAFFORD_SDK_VERSION_PATCH 0
#define SOFTAFFORD_SDK_VERSION_STRING "0.1.0"

/// The plugin ABI version. Bumped whenever an interface class, the descriptor or any type
/// that crosses the plugin boundary changes layout or virtual table. The loader refuses a
/// plugin built against another ABI version. A test build may override it (to fabricate an
/// incompatible plugin) by defining SOFTAFFORD_ABI_VERSION_OVERRIDE.
#ifdef SOFTAFFORD_ABI_VERSION_OVERRIDE
#define SOFTAFFORD_ABI_VERSION SOFTAFFORD_ABI_VERSION_OVERRIDE
#else
// 3: ControlInput::model is a ModelQuery*; FeatureDescriptor::setReference() and target();
//    PluginFactory::create<Interface>() (one typed virtual per kind); ControlInput::features
//    (FeatureFunction); Controller::predictedFeatures(), metricNames(), lastMetrics().
// 4: ActionSet (action_set.hpp) gains half-space offsets and an inward radius.
// 5: AffordanceScore gains area_metric and per_contact.
// 6: DeformationModel::providesContactJacobians() and contactJacobians() (optional);
//    ControlLimits::action_sets.
// 7: AffordanceMetric::manipulabilitySets() (optional; manipulability_sets.hpp).
// 8: SimulatedWorld::unconvergedSteps().
#define SOFTAFFORD_ABI_VERSION 8
#endif

#define SOFTAFFORD_STRINGIFY_DETAIL(x) #x
#define SOFTAFFORD_STRINGIFY(x) SOFTAFFORD_STRINGIFY_DETAIL(x)

/// A tag of the C++ toolchain a plugin was built with; interfaces are C++ classes, so a
/// plugin must share the host's standard library ABI. Compared by the loader.
#if defined(__clang__)
#define SOFTAFFORD_COMPILER_TAG "clang"
#elif defined(__GNUC__)
#define SOFTAFFORD_COMPILER_TAG "gcc"
#else
#define SOFTAFFORD_COMPILER_TAG "unknown"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI) && _GLIBCXX_USE_CXX11_ABI
#define SOFTAFFORD_STDLIB_TAG "libstdc++-cxx11"
#elif defined(_LIBCPP_VERSION)
#define SOFTAFFORD_STDLIB_TAG "libc++"
#else
#define SOFTAFFORD_STDLIB_TAG "libstdc++-old"
#endif
#define SOFTAFFORD_TOOLCHAIN_TAG SOFTAFFORD_COMPILER_TAG "/" SOFTAFFORD_STDLIB_TAG

namespace softafford {
/// The SDK version this code was compiled against, "MAJOR.MINOR.PATCH".
inline constexpr const char* kSdkVersion = SOFTAFFORD_SDK_VERSION_STRING;
inline constexpr unsigned kAbiVersion = SOFTAFFORD_ABI_VERSION;
}  // namespace softafford
