// Polar rotations of several 3x3 deformation gradients at once, one per SIMD lane (structure
// of arrays): polarRotation3 (rotation_kernels.hpp) vectorised ACROSS elements. Same
// interface rules and run-time choice of instruction set as batched_eigen3.hpp.
#pragma once

#include "simd_path.hpp"

namespace softafford::pd {

/// kSimdBatch matrices, entry e of lane l at [e][l]. In: F (row-major 3x3) and q, the warm
/// start (w, x, y, z; any norm). Out: q (the rotation, normalised), R (row-major 3x3) and
/// converged (0 where polarRotation3 would fall back to an SVD: the caller then calls it).
/// Lanes >= `lanes` are ignored.
struct Polar3Batch {
  double F[9][kSimdBatch];
  double q[4][kSimdBatch];
  double R[9][kSimdBatch];
  unsigned char converged[kSimdBatch];
};

/// The Newton iterations of polarRotation3 on tr(R^T F), lane by lane, on `path` (not Off).
void polarRotation3Batch(SimdPath path, int lanes, Polar3Batch& batch);

}  // namespace softafford::pd
