#include "softafford/source_location.hpp"

namespace softafford {

std::string SourceLocation::str() const {
  if (line <= 0) return file.empty() ? std::string("<unknown>") : file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace softafford
