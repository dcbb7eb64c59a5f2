// Test helper of the configuration tests: the message of the ConfigError an action throws.
#pragma once

#include <functional>
#include <string>

#include "softafford/config_error.hpp"

namespace softafford::config_test {

/// `e.what()` of the ConfigError `action` throws, or "(no ConfigError)".
inline std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

}  // namespace softafford::config_test
