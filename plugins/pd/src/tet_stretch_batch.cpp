#include "tet_stretch_batch.hpp"

#include "batched_polar3.hpp"

namespace softafford::pd {

void computeTetStretches(SimdPath path, TetStretchBatch& b) {
  // Polar rotations, side by side; the rare lane that needs polarRotation3's SVD fallback
  // gets polarRotation3 itself (from the same warm start).
  Polar3Batch polar;
  int polar_slot[kSimdBatch];
  int rotations = 0;
  for (int l = 0; l < b.lanes; ++l) {
    polar_slot[l] = -1;
    if (!b.needs_rotation[l] && !b.needs_svd[l]) continue;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) polar.F[r * 3 + c][rotations] = b.F[l](r, c);
    const Eigen::Quaterniond& q = *b.warm[l];
    polar.q[0][rotations] = q.w();
    polar.q[1][rotations] = q.x();
    polar.q[2][rotations] = q.y();
    polar.q[3][rotations] = q.z();
    polar_slot[l] = rotations++;
  }
  if (rotations > 0) polarRotation3Batch(path, rotations, polar);
  for (int l = 0; l < b.lanes; ++l) {
    const int k = polar_slot[l];
    if (k < 0) continue;
    if (!polar.converged[k]) {
      b.R[l] = polarRotation3(b.F[l], *b.warm[l]);
      continue;
    }
    *b.warm[l] = Eigen::Quaterniond(polar.q[0][k], polar.q[1][k], polar.q[2][k], polar.q[3][k]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b.R[l](r, c) = polar.R[r * 3 + c][k];
  }
  Eigen3Batch eigen;
  int slot[kSimdBatch];  // lane of the eigen batch per element lane, -1 if none
  int used = 0;
  for (int l = 0; l < b.lanes; ++l) {
    slot[l] = -1;
    if (!b.needs_svd[l]) continue;
    // As signedSvd3 and symmetricEigen3: the stretch, and V from the normalised warm start.
    const Mat3 X = b.R[l].transpose() * b.F[l];
    const Mat3 S = 0.5 * (X + X.transpose());
    Eigen::Quaterniond& q = *b.warm_eigen[l];
    q.normalize();
    const Mat3 V = q.toRotationMatrix();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        eigen.S[r * 3 + c][used] = S(r, c);
        eigen.V[r * 3 + c][used] = V(r, c);
      }
    slot[l] = used++;
  }
  if (used == 0) return;
  symmetricEigen3Batch(path, used, eigen);
  for (int l = 0; l < b.lanes; ++l) {
    const int k = slot[l];
    if (k < 0) continue;
    if (!eigen.converged[k]) {  // rare: the element-by-element solver and its fallback
      b.svd[l] = signedSvd3(b.F[l], b.R[l], b.warm_eigen[l]);
      continue;
    }
    Mat3 E;
    Eigen::Vector3d lambda;
    for (int r = 0; r < 3; ++r) {
      lambda(r) = eigen.lambda[r][k];
      for (int c = 0; c < 3; ++c) E(r, c) = eigen.V[r * 3 + c][k];
    }
    *b.warm_eigen[l] = Eigen::Quaterniond(E);
    b.svd[l] = signedSvd3FromEigen(b.R[l], E, lambda);
  }
}

void projectStretchSpectrum(SimdPath path, const TetStretchBatch& stretches, double lo, double hi,
                            VolumeSpectrum3Batch& spectrum) {
  spectrum.lo = lo;
  spectrum.hi = hi;
  for (int l = 0; l < stretches.lanes; ++l)
    for (int k = 0; k < 3; ++k)
      spectrum.s[k][l] = stretches.needs_svd[l] ? stretches.svd[l].s(k) : 1.0;
  volumeSpectrum3Batch(path, stretches.lanes, spectrum);
}

}  // namespace softafford::pd
