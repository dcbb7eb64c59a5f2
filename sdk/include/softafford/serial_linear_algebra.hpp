// Keeps the sparse and dense linear-algebra libraries a plugin calls (CHOLMOD, BLAS, LAPACK)
// on the calling thread.
//
// Debian's CHOLMOD opens a fixed OpenMP team of 4 threads inside supernodal factorisations,
// and OpenBLAS' OpenMP build sizes its teams by the OpenMP default (every core). On a small
// machine, or with the plugin's own threads busy, those teams oversubscribe the cores and
// spin-wait: a mid-sized factorisation measured 4.3 s single-threaded and 19 s with them.
// Plugins that parallelise their own loops (elements, Jacobian columns) should factorise and
// solve inside this scope.
#pragma once

#include "softafford/export.hpp"

namespace softafford {

/// While alive, OpenMP parallel regions opened by library code on this thread are inactive
/// and the default team size is 1 (OpenBLAS then runs single-threaded; with inactive
/// regions alone it would wait for team members that never start). Does nothing inside a
/// parallel region, where nested regions are inactive anyway. Not copyable; restores the
/// previous settings on destruction.
class SOFTAFFORD_API SerialLinearAlgebra {
 public:
  SerialLinearAlgebra();
  ~SerialLinearAlgebra();
  SerialLinearAlgebra(const SerialLinearAlgebra&) = delete;
  SerialLinearAlgebra& operator=(const SerialLinearAlgebra&) = delete;

 private:
  bool active_ = false;
  int saved_threads_ = 1, saved_levels_ = 1;
};

}  // namespace softafford
