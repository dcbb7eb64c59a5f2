// Error handling shared by the subcommands: every failure becomes a message and a status.
#pragma once

#include <cstdio>
#include <exception>
#include <new>

#include "arguments.hpp"
#include "plugin_library.hpp"
#include "softafford/config_error.hpp"

namespace softafford::cli {

/// Runs `body` and maps exceptions to exit statuses: usage and configuration errors 2
/// (each diagnostic on its own line), runtime faults 3.
template <class Body>
int guarded(const char* help, Body&& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "softafford: %s\n\n%s", e.what(), help);
    return 2;
  } catch (const ConfigError& e) {
    // Like a compiler, stop listing after the first screenfuls (a file of 100,000 bad keys).
    constexpr std::size_t kMaxListed = 200;
    const auto& diagnostics = e.diagnostics();
    for (std::size_t i = 0; i < diagnostics.size() && i < kMaxListed; ++i)
      std::fprintf(stderr, "%s\n", diagnostics[i].str().c_str());
    std::fprintf(stderr, "softafford: %zu configuration error%s", diagnostics.size(),
                 diagnostics.size() == 1 ? "" : "s");
    if (diagnostics.size() > kMaxListed)
      std::fprintf(stderr, " (the first %zu listed)", kMaxListed);
    std::fprintf(stderr, "\n");
    return 2;
  } catch (const core::PluginLoadError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const RuntimeFault& e) {
    std::fprintf(stderr, "fault: %s\n", e.what());
    return 3;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fault: out of memory\n");
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fault: %s\n", e.what());
    return 3;
  }
}

}  // namespace softafford::cli
