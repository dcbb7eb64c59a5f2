#include "simd_path.hpp"

#include <atomic>

namespace softafford::pd {

namespace {

std::atomic<SimdPath>& currentPath() {
  static std::atomic<SimdPath> path{bestSimdPath()};
  return path;
}

}  // namespace

bool simdPathAvailable(SimdPath path) {
  switch (path) {
    case SimdPath::Off:
    case SimdPath::Generic:
      return true;
#if SOFTAFFORD_PD_X86_DISPATCH
    case SimdPath::Avx2:
      return __builtin_cpu_supports("avx2");
    case SimdPath::Avx512:
      return __builtin_cpu_supports("avx512f");
#else
    default:
      return false;
#endif
  }
  return false;
}

SimdPath bestSimdPath() {
  for (SimdPath p : {SimdPath::Avx512, SimdPath::Avx2})
    if (simdPathAvailable(p)) return p;
  return SimdPath::Generic;
}

void setElementSimdPath(SimdPath path) {
  if (!simdPathAvailable(path))
    throw std::invalid_argument(std::string("pd: SIMD path ") + simdPathName(path) +
                                " is not available on this CPU");
  currentPath().store(path);
}

SimdPath elementSimdPath() {
  return currentPath().load();
}

const char* simdPathName(SimdPath path) {
  switch (path) {
    case SimdPath::Off:
      return "off";
    case SimdPath::Generic:
      return "generic";
    case SimdPath::Avx2:
      return "avx2";
    case SimdPath::Avx512:
      return "avx512";
  }
  return "?";
}

}  // namespace softafford::pd
