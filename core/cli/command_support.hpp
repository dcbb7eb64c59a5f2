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
    for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.str().c_str());
    std::fprintf(stderr, "softafford: %zu configuration error%s\n", e.diagnostics().size(),
                 e.diagnostics().size() == 1 ? "" : "s");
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
