// Closed-form and warm-started polar decompositions and signed SVDs of small deformation
// gradients: 2x2 (planar triangles), 3x3 (tetrahedra) and 3x2 (triangles in space).
//
// Conventions: the rotation R of the polar decomposition F = R S is the proper rotation that
// maximises tr(R^T F) (for an inverted element S then has one negative eigenvalue). The signed
// SVD is F = U diag(s) V^T with U, V proper rotations (square case) and s sorted descending,
// the last entry negative when det F < 0. For 3x2 F, U is 3x2 with orthonormal columns, s > 0
// and `normal` = U.col(0) x U.col(1).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace softafford::pd {

using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;

/// Polar rotation of a 2x2 matrix; `trace_s` = tr(R^T F) >= 0.
Mat2 polarRotation2(const Mat2& F, double* trace_s = nullptr);

/// Polar rotation of a 3x3 matrix by Newton iterations on tr(R^T F), warm-started from `q`
/// (updated in place). Falls back to an SVD if the iteration does not converge.
Mat3 polarRotation3(const Mat3& F, Eigen::Quaterniond& q);

/// Thin polar factor of a 3x2 matrix (columns orthonormal, R^T F symmetric positive).
/// `normal` receives the unit normal of the deformed plane; returns false if F is rank
/// deficient (then R is an arbitrary orthonormal frame).
bool polarRotation32(const Mat32& F, Mat32& R, Eigen::Vector3d& normal);

struct Svd2 {
  Mat2 U, V;
  Eigen::Vector2d s;
};
struct Svd3 {
  Mat3 U, V;
  Eigen::Vector3d s;
};
struct Svd32 {
  Mat32 U;
  Mat2 V;
  Eigen::Vector2d s;
  Eigen::Vector3d normal;
};

Svd2 signedSvd2(const Mat2& F);
/// The same given F's polar rotation R = polarRotation2(F).
Svd2 signedSvd2(const Mat2& F, const Mat2& R);
/// `R` is the polar rotation of F (from polarRotation3). `warm` (optional) holds the
/// eigenvectors of the previous call for this element as a quaternion and is updated.
Svd3 signedSvd3(const Mat3& F, const Mat3& R, Eigen::Quaterniond* warm = nullptr);
/// The signed SVD from the polar rotation R of F and the eigen-decomposition E diag(lambda) E^T
/// of the stretch sym(R^T F) (E a proper rotation, lambda unsorted): what signedSvd3 does after
/// its eigensolver (used by the batched kernels, batched_eigen3.hpp).
Svd3 signedSvd3FromEigen(const Mat3& R, const Mat3& E, const Eigen::Vector3d& lambda);

/// Eigen-decomposition S = V diag(lambda) V^T of a symmetric 3x3 matrix by cyclic Jacobi
/// rotations starting from the rotation `warm` (updated to V; V is a proper rotation,
/// lambda unsorted). Quadratically convergent; a warm start from a nearby S needs one or two
/// sweeps. Returns false if 12 sweeps did not reach an off-diagonal norm of 1e-15 ||S||.
bool symmetricEigen3(const Mat3& S, Eigen::Quaterniond& warm, Mat3& V, Eigen::Vector3d& lambda);
Svd32 svd32(const Mat32& F);

}  // namespace softafford::pd
