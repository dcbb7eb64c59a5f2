#include "tet_hessian_blocks.hpp"

#include <algorithm>

#include "batched_volume_spectrum3.hpp"
#include "rotation_kernels.hpp"
#include "tet_hessian_batch.hpp"
#include "tet_stretch_batch.hpp"

namespace softafford::pd {

void tetHessianBlocks(ConstraintGroup& g, const Eigen::MatrixXd& X,
                      const std::vector<int>& elements, int threads, bool parallel, SimdPath path,
                      const CorrectionSink& sink) {
  const int count = static_cast<int>(elements.size());
  const bool fused = g.kind == ProjectionKind::Rotation && !g.volume_weight.empty();
  const bool has_rotation = g.kind == ProjectionKind::Rotation;
  const bool has_volume = fused || g.kind == ProjectionKind::Volume;
  const int batches = (count + kSimdBatch - 1) / kSimdBatch;
#pragma omp parallel for num_threads(threads) schedule(static) if (parallel)
  for (int bi = 0; bi < batches; ++bi) {
    TetStretchBatch stretch;
    TetHessianBatch hb;
    const int begin = bi * kSimdBatch;
    const int lanes = stretch.lanes = std::min(kSimdBatch, count - begin);
    int index[kSimdBatch];
    for (int l = 0; l < lanes; ++l) {
      const int i = index[l] = elements[begin + l];
      const int* nodes = g.nodesOf(i);
      const Eigen::Map<const Eigen::Matrix<double, 4, 3>> G(g.gOf(i));
      Eigen::Matrix<double, 4, 3> Xe;
      for (int a = 0; a < 4; ++a) Xe.row(a) = X.row(nodes[a]);
      stretch.F[l] = Xe.transpose() * G;
      for (int a = 0; a < 4; ++a)
        for (int c = 0; c < 3; ++c) hb.G[a * 3 + c][l] = G(a, c);
      // As Kernel::volume: inside a band the projection needs no decomposition.
      const double p = stretch.F[l].determinant();
      stretch.needs_svd[l] =
          has_volume && !(g.range_min < g.range_max && p >= g.range_min && p <= g.range_max);
      stretch.needs_rotation[l] = has_rotation || stretch.needs_svd[l];
      stretch.warm[l] = &g.warm[i];
      stretch.warm_eigen[l] = has_volume ? &g.warm_eigen[i] : nullptr;
      const double w = g.weight[i];
      const double wv = fused ? g.volume_weight[i] : has_volume ? w : 0.0;
      hb.w_rotation[l] = has_rotation ? w - wv : 0.0;
      hb.w_volume[l] = wv;
    }
    computeTetStretches(path, stretch);
    VolumeSpectrum3Batch spectrum;  // as Kernel::volume and spectralDerivative
    projectStretchSpectrum(path, stretch, g.range_min, g.range_max, spectrum);
    for (int l = 0; l < lanes; ++l) {
      const Mat3& F = stretch.F[l];
      const bool spectral = stretch.needs_svd[l];
      const Mat3 R = stretch.needs_rotation[l] ? stretch.R[l] : Mat3::Identity();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double id = r == c ? 1.0 : 0.0;
          hb.F[r * 3 + c][l] = F(r, c);
          hb.R[r * 3 + c][l] = R(r, c);
          hb.U[r * 3 + c][l] = spectral ? stretch.svd[l].U(r, c) : id;
          hb.V[r * 3 + c][l] = spectral ? stretch.svd[l].V(r, c) : id;
          hb.Jh[r * 3 + c][l] = spectral ? spectrum.Jh[r * 3 + c][l] : id;
        }
      for (int k = 0; k < 3; ++k) {
        hb.csym[k][l] = spectral ? spectrum.csym[k][l] : 1.0;
        hb.canti[k][l] = spectral ? spectrum.canti[k][l] : 1.0;
      }
    }
    tetHessianBatch(path, lanes, hb);
    for (int l = 0; l < lanes; ++l) {
      double H[144];
      for (int p = 0, upper = 0; p < 12; ++p)
        for (int q = p; q < 12; ++q, ++upper) H[p * 12 + q] = H[q * 12 + p] = hb.H[upper][l];
      sink(index[l], H);
    }
  }
}

}  // namespace softafford::pd
