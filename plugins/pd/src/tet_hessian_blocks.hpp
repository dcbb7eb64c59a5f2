// The Hessian corrections of a tet group (hessianCorrections in constraint_group.hpp) on a
// batched SIMD path: kSimdBatch tets side by side through the polar rotation and signed SVD
// (tet_stretch_batch.hpp), the volume projection's spectrum (batched_volume_spectrum3.hpp) and
// the 12x12 blocks (tet_hessian_batch.hpp). The blocks equal the element-by-element kernels'
// to round-off (pd_simd_test).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "constraint_group.hpp"
#include "simd_path.hpp"

namespace softafford::pd {

/// hessianCorrections for a Rotation or Volume group of tets (3 x 3 F, 4 nodes) on `path`
/// (not SimdPath::Off); the batches of `elements` run on `threads` threads if `parallel`.
void tetHessianBlocks(ConstraintGroup& group, const Eigen::MatrixXd& X,
                      const std::vector<int>& elements, int threads, bool parallel, SimdPath path,
                      const CorrectionSink& sink);

}  // namespace softafford::pd
