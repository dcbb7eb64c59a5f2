// The volume projection of several tets' singular values at once, one tet per SIMD lane
// (structure of arrays): volumeSpectrum<3> and the pair coefficients of spectralDerivative
// (constraint_group.cpp) vectorised ACROSS elements. The Newton iteration on the multiplier
// kappa is a chain of dependent square roots and divisions per element; kSimdBatch elements
// side by side fill the vector units instead of waiting on it. Same interface rules and
// run-time choice of instruction set as batched_eigen3.hpp; the results are those of
// volumeSpectrum<3> up to round-off (tested to 1e-12). The rare lanes below half the product
// (volume_spectrum.hpp: a minus root may be the closest point) get the scalar exact solve.
#pragma once

#include "simd_path.hpp"

namespace softafford::pd {

/// Entry e of lane l at [e][l]. For lanes whose product s0 s1 s2 is outside [lo, hi] (or
/// lo == hi): the closest h (prod h = clamp(prod s, lo, hi)) to |s| as volumeSpectrum<3>.
/// Lanes >= `lanes` are ignored.
struct VolumeSpectrum3Batch {
  double lo = 1.0, hi = 1.0;    ///< in: the volume range
  double s[3][kSimdBatch];      ///< in: signed singular values; out: |s| clamped below at 1e-9
  double h[3][kSimdBatch];      ///< out: projected singular values
  double r[3][kSimdBatch];      ///< out: 2 h - s (sqrt(s_k^2 + 4 mu), < 0 on a minus root)
  double Jh[9][kSimdBatch];     ///< out: dh/ds (row-major), kappa's dependence on s included
  double csym[3][kSimdBatch];   ///< out: (h_i - h_j)/(s_i - s_j), pairs (0,1), (0,2), (1,2)
  double canti[3][kSimdBatch];  ///< out: (h_i + h_j)/(s_i + s_j), same pairs
};

/// Fills the outputs of lanes 0..lanes-1 on `path` (not SimdPath::Off).
void volumeSpectrum3Batch(SimdPath path, int lanes, VolumeSpectrum3Batch& batch);

/// The outputs of lane l by exactVolumeSpectrum<3> (volume_spectrum.hpp): the lanes with
/// c < s0 s1 s2 / 2, c = clamp(prod s, lo, hi), b.s[.][l] already |s| clamped.
void exactVolumeSpectrumLane(VolumeSpectrum3Batch& b, int l, double c);

}  // namespace softafford::pd
