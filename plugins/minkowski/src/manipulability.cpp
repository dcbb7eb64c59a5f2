#include "manipulability.hpp"

#include <Eigen/Dense>

namespace softafford::minkowski {

double manipulability(const Matrix& block) {
  // Product of singular values: sqrt(det(J J^T)) without the round-off of det near 0.
  const Eigen::JacobiSVD<Matrix> svd(block);
  return svd.singularValues().prod();
}

}  // namespace softafford::minkowski
