#include "rotation_kernels.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>

namespace softafford::pd {

Mat2 polarRotation2(const Mat2& F, double* trace_s) {
  const double x = F(0, 0) + F(1, 1);
  const double y = F(1, 0) - F(0, 1);
  const double r = std::hypot(x, y);
  Mat2 R = Mat2::Identity();
  if (r > 0.0) {
    const double c = x / r, s = y / r;
    R << c, -s, s, c;
  }
  if (trace_s) *trace_s = r;
  return R;
}

namespace {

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
    Eigen::LLT<Mat3> llt(Hm);
    if (llt.info() == Eigen::Success && Hm.diagonal().minCoeff() > 1e-12 * scale) {
      w = llt.solve(g);
    } else {
      w = g / (std::abs(trace) + 1e-12 * scale);
    }
    double angle = w.norm();
    if (angle < 1e-15) {
      converged = true;
      break;
    }
    if (angle > 1.0) {
      w *= 1.0 / angle;
      angle = 1.0;
    }
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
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
  Svd2 out;
  const Mat2 R = polarRotation2(F);
  Mat2 S = R.transpose() * F;
  const double p = S(0, 0), r = S(1, 1), c = 0.5 * (S(0, 1) + S(1, 0));
  const double mean = 0.5 * (p + r), half = 0.5 * (p - r);
  const double radius = std::hypot(half, c);
  out.s = Eigen::Vector2d(mean + radius, mean - radius);
  const double phi = 0.5 * std::atan2(c, half);
  const double cp = std::cos(phi), sp = std::sin(phi);
  out.V << cp, -sp, sp, cp;
  out.U = R * out.V;
  return out;
}

Svd3 signedSvd3(const Mat3& F, const Mat3& R) {
  Svd3 out;
  const Mat3 X = R.transpose() * F;
  const Mat3 S = 0.5 * (X + X.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3> eig(S);
  const Mat3& E = eig.eigenvectors();
  const Eigen::Vector3d& lambda = eig.eigenvalues();  // ascending
  out.s = Eigen::Vector3d(lambda(2), lambda(1), lambda(0));
  out.V.col(0) = E.col(2);
  out.V.col(1) = E.col(1);
  out.V.col(2) = E.col(0);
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
