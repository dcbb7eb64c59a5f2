// Cyclic Jacobi eigen-decompositions of several symmetric 3x3 matrices at once, one matrix per
// SIMD lane (structure of arrays): the warm-started eigensolver of the tets' volume term
// (symmetricEigen3 in rotation_kernels.hpp) vectorised ACROSS elements. One element's Jacobi
// sweeps are a chain of dependent divisions and square roots; kSimdBatch elements side by
// side fill the vector units instead of waiting on that chain.
//
// The kernels take plain arrays only (no Eigen type crosses this interface), so the file can
// be compiled for several instruction sets in one binary: the path is chosen at run time from
// what the CPU supports (AVX-512, AVX2, or the baseline x86-64 SSE2 build), and every path
// computes what symmetricEigen3 computes, lane by lane (tested equal to 1e-12).
#pragma once

#include "simd_path.hpp"

namespace softafford::pd {

/// kSimdBatch symmetric matrices in structure-of-arrays form: entry e of lane l at [e][l].
/// In: S (row-major 3x3, symmetric) and the warm-start rotation V (row-major 3x3, proper
/// rotation: the eigenvectors of a nearby matrix, as columns). Out: V (eigenvectors as
/// columns, a proper rotation), lambda (unsorted eigenvalues, S = V diag(lambda) V^T) and
/// converged (0 if 12 sweeps did not reach an off-diagonal norm of 1e-15 ||S||_F, as
/// symmetricEigen3). Lanes >= `lanes` are ignored (their outputs are unspecified).
struct Eigen3Batch {
  double S[9][kSimdBatch];
  double V[9][kSimdBatch];
  double lambda[3][kSimdBatch];
  unsigned char converged[kSimdBatch];
};

/// Runs the batch on `path` (not Off).
void symmetricEigen3Batch(SimdPath path, int lanes, Eigen3Batch& batch);

}  // namespace softafford::pd
