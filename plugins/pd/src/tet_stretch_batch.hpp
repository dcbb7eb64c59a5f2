// The polar rotations and signed SVDs of up to kSimdBatch tetrahedra's deformation gradients,
// computed side by side (batched_polar3.hpp, batched_eigen3.hpp): the same results and
// warm-start updates as polarRotation3 and signedSvd3 element by element.
#pragma once

#include "batched_eigen3.hpp"
#include "batched_volume_spectrum3.hpp"
#include "rotation_kernels.hpp"

namespace softafford::pd {

struct TetStretchBatch {
  int lanes = 0;
  Mat3 F[kSimdBatch];                          ///< in: deformation gradients
  bool needs_rotation[kSimdBatch];             ///< in: lanes whose polar rotation is wanted
  bool needs_svd[kSimdBatch];                  ///< in: lanes whose signed SVD is wanted (and R)
  Eigen::Quaterniond* warm[kSimdBatch];        ///< in/out: polar warm starts
  Eigen::Quaterniond* warm_eigen[kSimdBatch];  ///< in/out: stretch eigenvector warm starts
  Mat3 R[kSimdBatch];                          ///< out: polar rotations (lanes that need it)
  Svd3 svd[kSimdBatch];                        ///< out: signed SVDs (lanes with needs_svd)
};

/// Fills R and svd of the lanes that need them, on `path` (not SimdPath::Off).
void computeTetStretches(SimdPath path, TetStretchBatch& batch);

/// The volume projection (range [lo, hi]) of the singular values of `stretches` (after
/// computeTetStretches), on `path`: lanes without an SVD get the rest state's s = 1.
void projectStretchSpectrum(SimdPath path, const TetStretchBatch& stretches, double lo, double hi,
                            VolumeSpectrum3Batch& spectrum);

}  // namespace softafford::pd
