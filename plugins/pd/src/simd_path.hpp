// The SIMD paths of pd's batched element kernels, chosen at run time, and the dispatch of one
// batch kernel to the variant compiled for a path.
//
// A batched kernel is one source function over plain arrays (structure of arrays, one element
// per lane) compiled several times in its own file: for the baseline instruction set and, on
// x86 with GCC or Clang, with target("avx2") and target("avx512f"). runBatch() calls the variant
// of the path; every path computes the same numbers (tested to 1e-12 in pd_simd_test).
#pragma once

#include <stdexcept>
#include <string>

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define SOFTAFFORD_PD_X86_DISPATCH 1
#else
#define SOFTAFFORD_PD_X86_DISPATCH 0
#endif

/// Marks a loop over the lanes of a batch to be vectorised as a loop.
#define SOFTAFFORD_LANES _Pragma("omp simd")

namespace softafford::pd {

/// Elements per batch (the AVX-512 width; AVX2 and SSE2 use 2 and 4 registers per quantity).
constexpr int kSimdBatch = 8;

enum class SimdPath {
  Off,      ///< no batching: the element kernels work element by element
  Generic,  ///< batched, compiled for the baseline instruction set (x86-64: SSE2)
  Avx2,     ///< batched, compiled for AVX2
  Avx512    ///< batched, compiled for AVX-512F
};

/// True if this CPU (and build) can run `path`.
bool simdPathAvailable(SimdPath path);
/// The widest available path.
SimdPath bestSimdPath();
/// The path the element kernels use (initially bestSimdPath()). Process-wide; benchmarks and
/// tests switch it to compare the paths. Throws std::invalid_argument if not available.
void setElementSimdPath(SimdPath path);
SimdPath elementSimdPath();
const char* simdPathName(SimdPath path);

/// The variants of one batch kernel, `void(int lanes, Batch&)`, one per compiled path.
template <class Batch>
struct BatchKernel {
  const char* name;  ///< for errors
  void (*generic)(int lanes, Batch&);
#if SOFTAFFORD_PD_X86_DISPATCH
  void (*avx2)(int lanes, Batch&);
  void (*avx512)(int lanes, Batch&);
#endif
};

/// Runs `kernel` on `path` (not Off) for lanes 0..lanes-1 (0 <= lanes <= kSimdBatch; throws
/// std::invalid_argument otherwise).
template <class Batch>
void runBatch(const BatchKernel<Batch>& kernel, SimdPath path, int lanes, Batch& batch) {
  if (lanes < 0 || lanes > kSimdBatch)
    throw std::invalid_argument(std::string(kernel.name) + ": lanes out of range");
  switch (path) {
#if SOFTAFFORD_PD_X86_DISPATCH
    case SimdPath::Avx512:
      kernel.avx512(lanes, batch);
      return;
    case SimdPath::Avx2:
      kernel.avx2(lanes, batch);
      return;
#endif
    case SimdPath::Generic:
      kernel.generic(lanes, batch);
      return;
    default:
      throw std::invalid_argument(std::string(kernel.name) + ": path " + simdPathName(path) +
                                  " cannot run a batch");
  }
}

}  // namespace softafford::pd

/// Defines `void NAME(SimdPath path, int lanes, BATCH& batch)` (declared in the kernel's
/// header), which runs LANES_FUNCTION, `void(int lanes, BATCH&)`, compiled for the path: the
/// function is always_inline and defined in the same file, so that each target-specific
/// wrapper gets its own copy of the body. Use inside namespace softafford::pd.
#if SOFTAFFORD_PD_X86_DISPATCH
#define SOFTAFFORD_PD_BATCH_KERNEL(NAME, BATCH, LANES_FUNCTION)                                 \
  namespace {                                                                                   \
  void NAME##Generic(int lanes, BATCH& b) {                                                     \
    LANES_FUNCTION(lanes, b);                                                                   \
  }                                                                                             \
  __attribute__((target("avx2"))) void NAME##Avx2(int lanes, BATCH& b) {                        \
    LANES_FUNCTION(lanes, b);                                                                   \
  }                                                                                             \
  __attribute__((target("avx512f"))) void NAME##Avx512(int lanes, BATCH& b) {                   \
    LANES_FUNCTION(lanes, b);                                                                   \
  }                                                                                             \
  }                                                                                             \
  void NAME(SimdPath path, int lanes, BATCH& batch) {                                           \
    static constexpr BatchKernel<BATCH> kernel{#NAME, NAME##Generic, NAME##Avx2, NAME##Avx512}; \
    runBatch(kernel, path, lanes, batch);                                                       \
  }
#else
#define SOFTAFFORD_PD_BATCH_KERNEL(NAME, BATCH, LANES_FUNCTION)       \
  namespace {                                                         \
  void NAME##Generic(int lanes, BATCH& b) {                           \
    LANES_FUNCTION(lanes, b);                                         \
  }                                                                   \
  }                                                                   \
  void NAME(SimdPath path, int lanes, BATCH& batch) {                 \
    static constexpr BatchKernel<BATCH> kernel{#NAME, NAME##Generic}; \
    runBatch(kernel, path, lanes, batch);                             \
  }
#endif
