#include "rotation_kernels.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace softafford::pd {

Mat2 polarRotation2(const Mat2& F, double* trace_s) {
  const double x = F(0, 0) + F(1, 1);
  const double y = F(1, 0) - F(0, 1);
  // Deformation gradients are far from over- and underflow: no need for hypot's scaling.
  const double r = std::sqrt(x * x + y * y);
  Mat2 R = Mat2::Identity();
  if (r > 0.0) {
    const double c = x / r, s = y / r;
    R << c, -s, s, c;
  }
  if (trace_s) *trace_s = r;
  return R;
}

namespace {

// Solves M w = g for a symmetric M by cofactors; false unless M is positive definite
// (Sylvester's criterion on the leading minors, each above `floor`).
bool solveSpd3(const Mat3& M, const Eigen::Vector3d& g, double floor, Eigen::Vector3d& w) {
  const double m00 = M(0, 0), m01 = M(0, 1), m02 = M(0, 2), m11 = M(1, 1), m12 = M(1, 2),
               m22 = M(2, 2);
  const double c00 = m11 * m22 - m12 * m12, c01 = m02 * m12 - m01 * m22,
               c02 = m01 * m12 - m02 * m11;
  const double minor2 = m00 * m11 - m01 * m01;
  const double det = m00 * c00 + m01 * c01 + m02 * c02;
  if (!(m00 > floor && minor2 > floor * floor && det > floor * floor * floor)) return false;
  const double c11 = m00 * m22 - m02 * m02, c12 = m01 * m02 - m00 * m12;
  const double inv = 1.0 / det;
  w(0) = (c00 * g(0) + c01 * g(1) + c02 * g(2)) * inv;
  w(1) = (c01 * g(0) + c11 * g(1) + c12 * g(2)) * inv;
  w(2) = (c02 * g(0) + c12 * g(1) + minor2 * g(2)) * inv;
  return true;
}

Mat3 rotationFromSvd(const Mat3& F) {
  Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 U = svd.matrixU();
  const Mat3& V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0.0) U.col(2) = -U.col(2);
  return U * V.transpose();
}

}  // namespace

Mat3 polarRotation3(const Mat3& F, Eigen::Quaterniond& q) {
  q.normalize();
  Mat3 R = q.toRotationMatrix();
  bool converged = false;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const Mat3 X = R.transpose() * F;
    const Eigen::Vector3d g(X(2, 1) - X(1, 2), X(0, 2) - X(2, 0), X(1, 0) - X(0, 1));
    const Mat3 S = 0.5 * (X + X.transpose());
    const double trace = S.trace();
    const double scale = F.norm();
    if (scale == 0.0) {
      converged = true;
      break;
    }
    if (trace <= 0.0 && iteration == 0) break;  // warm start far off: use the SVD
    Eigen::Vector3d w;
    const Mat3 Hm = trace * Mat3::Identity() - S;
    if (!solveSpd3(Hm, g, 1e-12 * scale, w)) w = g / (std::abs(trace) + 1e-12 * scale);
    double angle = w.norm();
    if (angle < 1e-15) {
      converged = true;
      break;
    }
    if (angle > 1.0) {
      w *= 1.0 / angle;
      angle = 1.0;
    }
    // Retraction by the Cayley-like quaternion (1, w/2): exact to first order in w, so the
    // Newton iteration stays quadratic, and no sine or cosine is needed.
    q = q * Eigen::Quaterniond(1.0, 0.5 * w(0), 0.5 * w(1), 0.5 * w(2));
    q.normalize();
    R = q.toRotationMatrix();
    if (angle < 1e-9) {  // quadratic convergence: the next correction is below round-off
      converged = true;
      break;
    }
  }
  if (!converged) {
    R = rotationFromSvd(F);
    q = Eigen::Quaterniond(R);
    q.normalize();
    R = q.toRotationMatrix();
  }
  return R;
}

Svd2 signedSvd2(const Mat2& F) {
  return signedSvd2(F, polarRotation2(F));
}

Svd2 signedSvd2(const Mat2& F, const Mat2& R) {
  Svd2 out;
  Mat2 S = R.transpose() * F;
  const double p = S(0, 0), r = S(1, 1), c = 0.5 * (S(0, 1) + S(1, 0));
  const double mean = 0.5 * (p + r), half = 0.5 * (p - r);
  const double radius = std::sqrt(half * half + c * c);
  out.s = Eigen::Vector2d(mean + radius, mean - radius);
  // V rotates by phi = atan2(c, half) / 2 in (-pi/2, pi/2]: cos phi >= 0 and sin phi has the
  // sign of c, from the half-angle formulas of cos 2 phi = half / radius and sin 2 phi =
  // c / radius (the larger of the two roots taken, the other from sin 2 phi = 2 sin cos).
  double cp = 1.0, sp = 0.0;
  if (radius > 0.0) {
    const double cos2 = half / radius, sin2 = c / radius;
    if (cos2 >= 0.0) {
      cp = std::sqrt(0.5 * (1.0 + cos2));
      sp = sin2 / (2.0 * cp);
    } else {
      sp = std::copysign(std::sqrt(0.5 * (1.0 - cos2)), sin2);
      cp = sin2 / (2.0 * sp);
    }
  }
  out.V << cp, -sp, sp, cp;
  out.U = R * out.V;
  return out;
}

bool symmetricEigen3(const Mat3& S, Eigen::Quaterniond& warm, Mat3& V, Eigen::Vector3d& lambda) {
  warm.normalize();
  V = warm.toRotationMatrix();
  Mat3 D = V.transpose() * S * V;
  const double scale = S.norm();
  bool converged = scale == 0.0;
  for (int sweep = 0; sweep < 12 && !converged; ++sweep) {
    const double off = D(0, 1) * D(0, 1) + D(0, 2) * D(0, 2) + D(1, 2) * D(1, 2);
    if (off <= (1e-15 * scale) * (1e-15 * scale)) {
      converged = true;
      break;
    }
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        const double apq = D(p, q);
        if (apq == 0.0) continue;
        // Rotation in the (p, q) plane zeroing D(p, q) (Golub & Van Loan, Alg. 8.5.1).
        const double tau = (D(q, q) - D(p, p)) / (2.0 * apq);
        const double t = (tau >= 0.0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1.0 + tau * tau));
        const double cs = 1.0 / std::sqrt(1.0 + t * t), sn = t * cs;
        for (int k = 0; k < 3; ++k) {  // D <- D J (columns p, q)
          const double dkp = D(k, p), dkq = D(k, q);
          D(k, p) = cs * dkp - sn * dkq;
          D(k, q) = sn * dkp + cs * dkq;
        }
        for (int k = 0; k < 3; ++k) {  // D <- J^T D (rows p, q)
          const double dpk = D(p, k), dqk = D(q, k);
          D(p, k) = cs * dpk - sn * dqk;
          D(q, k) = sn * dpk + cs * dqk;
        }
        for (int k = 0; k < 3; ++k) {  // V <- V J
          const double vkp = V(k, p), vkq = V(k, q);
          V(k, p) = cs * vkp - sn * vkq;
          V(k, q) = sn * vkp + cs * vkq;
        }
      }
  }
  lambda = D.diagonal();
  warm = Eigen::Quaterniond(V);
  return converged;
}

Svd3 signedSvd3(const Mat3& F, const Mat3& R, Eigen::Quaterniond* warm) {
  const Mat3 X = R.transpose() * F;
  const Mat3 S = 0.5 * (X + X.transpose());
  Eigen::Quaterniond local = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond& q = warm ? *warm : local;
  Mat3 E;
  Eigen::Vector3d lambda;
  if (!symmetricEigen3(S, q, E, lambda)) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(S);
    E = eig.eigenvectors();
    lambda = eig.eigenvalues();
    if (E.determinant() < 0.0) E.col(0) = -E.col(0);
    q = Eigen::Quaterniond(E);
  }
  return signedSvd3FromEigen(R, E, lambda);
}

Svd3 signedSvd3FromEigen(const Mat3& R, const Mat3& E, const Eigen::Vector3d& lambda) {
  Svd3 out;
  // Sort descending; a column permutation keeps V a rotation up to the sign of one column.
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return lambda(a) > lambda(b); });
  for (int k = 0; k < 3; ++k) {
    out.s(k) = lambda(order[k]);
    out.V.col(k) = E.col(order[k]);
  }
  if (out.V.determinant() < 0.0) out.V.col(2) = -out.V.col(2);
  out.U = R * out.V;
  return out;
}

namespace {

// F = Q T with Q 3x2 orthonormal and T upper triangular with T(0,0), T(1,1) >= 0.
bool thinQr(const Mat32& F, Mat32& Q, Mat2& T) {
  const Eigen::Vector3d f0 = F.col(0), f1 = F.col(1);
  const double scale = F.norm();
  const double t00 = f0.norm();
  bool full_rank = scale > 0.0 && t00 > 1e-13 * scale;
  Eigen::Vector3d q0 = full_rank ? Eigen::Vector3d(f0 / t00) : Eigen::Vector3d::UnitX();
  const double t01 = q0.dot(f1);
  Eigen::Vector3d u = f1 - t01 * q0;
  double t11 = u.norm();
  Eigen::Vector3d q1;
  if (t11 > 1e-13 * scale) {
    q1 = u / t11;
  } else {
    full_rank = false;
    q1 = q0.unitOrthogonal();
    t11 = 0.0;
  }
  Q.col(0) = q0;
  Q.col(1) = q1;
  T << t00, t01, 0.0, t11;
  return full_rank;
}

}  // namespace

bool polarRotation32(const Mat32& F, Mat32& R, Eigen::Vector3d& normal) {
  Mat32 Q;
  Mat2 T;
  const bool full_rank = thinQr(F, Q, T);
  R = Q * polarRotation2(T);
  normal = Q.col(0).cross(Q.col(1));
  return full_rank;
}

Svd32 svd32(const Mat32& F) {
  Svd32 out;
  Mat32 Q;
  Mat2 T;
  thinQr(F, Q, T);
  const Svd2 t = signedSvd2(T);
  out.U = Q * t.U;
  out.V = t.V;
  out.s = t.s;
  out.normal = Q.col(0).cross(Q.col(1));
  return out;
}

}  // namespace softafford::pd
