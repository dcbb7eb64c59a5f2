// A point as text for messages: "(x, y)" or "(x, y, z)", coordinates in metres.
#pragma once

#include <sstream>
#include <string>

#include "softafford/types.hpp"

namespace softafford::sim_tissue {

inline std::string pointText(const Vector& p) {
  std::ostringstream out;
  out << "(";
  for (Index k = 0; k < p.size(); ++k) out << (k ? ", " : "") << p[k];
  out << ")";
  return out.str();
}

}  // namespace softafford::sim_tissue
