// CPU time of the calling thread (s), for the per-stage split of a control step: unlike a
// wall clock it does not count the time the thread waits for a core on a loaded machine.
#pragma once

#include <time.h>

namespace softafford::mpc {

inline double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace softafford::mpc
