// Small features for the MPC tests, written independently of the plugins' features.
#pragma once

#include <cmath>

#include "function_features.hpp"

namespace softafford::mpc::testing {

/// kappa = A s + c: linear features (o x (d*e)).
inline FunctionFeatures linearFeatures(const Matrix& A, const Vector& c) {
  return FunctionFeatures(
      static_cast<int>(A.rows()), [A, c](const Vector& s) -> Vector { return A * s + c; },
      [A](const Vector&) -> Matrix { return A; });
}

/// 2D, two markers: kappa = [|s1 - s0|, (s0 - p0) . n, (s1 - p0) . n]: the pre-tension task's
/// distance and both markers' signed distances to the line through p0 with unit normal n.
inline FunctionFeatures distanceAndLine(const Vector& p0, const Vector& n) {
  return FunctionFeatures(
      3,
      [p0, n](const Vector& s) -> Vector {
        Vector k(3);
        k << (s.segment(2, 2) - s.segment(0, 2)).norm(), (s.segment(0, 2) - p0).dot(n),
            (s.segment(2, 2) - p0).dot(n);
        return k;
      },
      [n](const Vector& s) -> Matrix {
        const Vector r = s.segment(2, 2) - s.segment(0, 2);
        const Vector u = r / r.norm();
        Matrix J = Matrix::Zero(3, 4);
        J.block(0, 0, 1, 2) = -u.transpose();
        J.block(0, 2, 1, 2) = u.transpose();
        J.block(1, 0, 1, 2) = n.transpose();
        J.block(2, 2, 1, 2) = n.transpose();
        return J;
      });
}

}  // namespace softafford::mpc::testing
