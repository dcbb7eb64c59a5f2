// Single-contact Jacobian blocks and their manipulability (paper eqs. 20, 22).
#pragma once

#include "softafford/types.hpp"

namespace softafford::minkowski {

/// J_ij (d x d, m/m): the rows of marker i in contact j's marker Jacobian d s / d u_j
/// ((d*e) x d, markers stacked node-major).
inline Matrix markerBlock(const Matrix& marker_jacobian, int marker, int dimension) {
  return marker_jacobian.middleRows(static_cast<Index>(dimension) * marker, dimension);
}

/// Y_ij = sqrt(det(J_ij J_ij^T)) (eq. 22), dimensionless; the product of J_ij's singular
/// values, so 0 (not NaN) for a rank-deficient block. The area (volume) of J_ij G is
/// Y_ij times that of G (eq. 23).
double manipulability(const Matrix& block);

}  // namespace softafford::minkowski
