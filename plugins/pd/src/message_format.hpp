// Numbers in the pd plugin's diagnostic messages: three significant digits.
#pragma once

#include <cstdio>
#include <string>

namespace softafford::pd {

inline std::string shortNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

}  // namespace softafford::pd
