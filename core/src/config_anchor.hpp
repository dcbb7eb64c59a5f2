// Every configuration error names a place: diagnostics thrown without one (a plugin's
// setContacts(), a nested schema default) are anchored at the section being built.
#pragma once

#include <string>
#include <utility>

#include "softafford/config_error.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

/// `error` with every diagnostic that has no line anchored at `at` (its location, and its
/// key path when the diagnostic has none).
ConfigError anchoredAt(const ConfigError& error, const Value& at);

/// An error about a whole file or directory (no line to point at): `FILE: error: message`.
ConfigError fileError(const std::string& file, const std::string& message);

/// Runs `body`; a ConfigError from it is rethrown anchored at `at`.
template <class Body>
decltype(auto) anchoring(const Value& at, Body&& body) {
  try {
    return std::forward<Body>(body)();
  } catch (const ConfigError& e) {
    throw anchoredAt(e, at);
  }
}

}  // namespace softafford::core
