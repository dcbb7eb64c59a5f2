// Numeric types shared by every interface.
//
// Conventions used across the SDK:
// - SI units throughout: metres, seconds, kilograms, pascals.
// - d is the spatial dimension (2 or 3). Point sets are stacked node-major into one vector:
//   q = [x0, y0, (z0), x1, y1, ...], so node i, axis k is entry d*i + k.
// - n nodes, l contacts, e markers, o feature components.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

namespace softafford {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major
using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Index = Eigen::Index;

/// Node indices of a mesh (0-based).
using NodeList = std::vector<int>;

}  // namespace softafford
