#include "fem_material.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

namespace softafford::fem {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Matrix3 unitMatrix(int vec_index) {
  Matrix3 e = Matrix3::Zero();
  e(vec_index % 3, vec_index / 3) = 1.0;
  return e;
}

Eigen::Map<const Eigen::Matrix<double, 9, 1>> vec(const Matrix3& m) {
  return Eigen::Map<const Eigen::Matrix<double, 9, 1>>(m.data());
}

// Fills out.tangent column by column from a directional derivative dP(dF).
template <class DirectionalDerivative>
void fillTangent(const DirectionalDerivative& dP, StressResponse3& out) {
  for (int k = 0; k < 9; ++k) out.tangent.col(k) = vec(dP(unitMatrix(k)));
}

bool neoHookean(const Lame& lame, const Matrix3& F, bool want_tangent, StressResponse3& out) {
  const double J = F.determinant();
  if (!(J > 0.0)) return false;
  const Matrix3 Finv = F.inverse();
  const Matrix3 FinvT = Finv.transpose();
  const double logJ = std::log(J);
  const double mu = lame.mu, lambda = lame.lambda;
  out.energy = 0.5 * mu * (F.squaredNorm() - 3.0) - mu * logJ + 0.5 * lambda * logJ * logJ;
  out.stress = mu * F + (lambda * logJ - mu) * FinvT;
  if (want_tangent) {
    fillTangent(
        [&](const Matrix3& dF) -> Matrix3 {
          return mu * dF + lambda * (Finv * dF).trace() * FinvT -
                 (lambda * logJ - mu) * (FinvT * dF.transpose() * FinvT);
        },
        out);
  }
  return true;
}

bool neoHookeanIsochoric(const Lame& lame, const Matrix3& F, bool want_tangent,
                         StressResponse3& out) {
  const double J = F.determinant();
  if (!(J > 0.0)) return false;
  const double mu = lame.mu;
  const double kappa = lame.lambda + 2.0 * lame.mu / 3.0;
  const Matrix3 Finv = F.inverse();
  const Matrix3 FinvT = Finv.transpose();
  const double I1 = F.squaredNorm();
  const double a = std::pow(J, -2.0 / 3.0);
  out.energy = 0.5 * mu * (a * I1 - 3.0) + 0.25 * kappa * (J * J - 1.0 - 2.0 * std::log(J));
  const Matrix3 dev = F - (I1 / 3.0) * FinvT;
  out.stress = mu * a * dev + 0.5 * kappa * (J * J - 1.0) * FinvT;
  if (want_tangent) {
    fillTangent(
        [&](const Matrix3& dF) -> Matrix3 {
          const double trFinvdF = (Finv * dF).trace();
          const Matrix3 dFinvT = -FinvT * dF.transpose() * FinvT;
          const double da = -2.0 / 3.0 * a * trFinvdF;
          const double dI1 = 2.0 * (F.array() * dF.array()).sum();
          const Matrix3 d_dev = dF - (dI1 / 3.0) * FinvT - (I1 / 3.0) * dFinvT;
          return mu * (da * dev + a * d_dev) +
                 0.5 * kappa * (2.0 * J * J * trFinvdF * FinvT + (J * J - 1.0) * dFinvT);
        },
        out);
  }
  return true;
}

Matrix3 cross(const Eigen::Vector3d& w) {
  Matrix3 m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

bool corotational(const Lame& lame, const Matrix3& F, bool want_tangent, StressResponse3& out) {
  Eigen::JacobiSVD<Matrix3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 U = svd.matrixU();
  const Matrix3 V = svd.matrixV();
  Eigen::Vector3d sigma = svd.singularValues();
  if ((U * V.transpose()).determinant() < 0.0) {  // inverted: a proper rotation, signed sigma
    U.col(2) = -U.col(2);
    sigma(2) = -sigma(2);
  }
  const Matrix3 R = U * V.transpose();
  const Matrix3 S = V * sigma.asDiagonal() * V.transpose();
  const double mu = lame.mu, lambda = lame.lambda;
  const double trace_strain = sigma.sum() - 3.0;
  out.energy =
      mu * (sigma.array() - 1.0).square().sum() + 0.5 * lambda * trace_strain * trace_strain;
  out.stress = 2.0 * mu * (F - R) + lambda * trace_strain * R;
  if (want_tangent) {
    // dR = R [w]x with (tr(S) I - S) w = axial(R^T dF - dF^T R); eigenvalues sigma_i + sigma_j.
    const double min_pair =
        std::min({sigma(0) + sigma(1), sigma(0) + sigma(2), sigma(1) + sigma(2)});
    if (!(min_pair > 1e-12 * std::max(1.0, sigma.cwiseAbs().maxCoeff()))) return false;
    const Matrix3 G = (S.trace() * Matrix3::Identity() - S).inverse();
    const double rotation_coefficient = lambda * trace_strain - 2.0 * mu;
    fillTangent(
        [&](const Matrix3& dF) -> Matrix3 {
          const Matrix3 A = R.transpose() * dF;
          const Eigen::Vector3d axial(A(2, 1) - A(1, 2), A(0, 2) - A(2, 0), A(1, 0) - A(0, 1));
          const Matrix3 dR = R * cross(G * axial);
          return 2.0 * mu * dF + rotation_coefficient * dR + lambda * A.trace() * R;
        },
        out);
  }
  return true;
}

bool linear(const Lame& lame, const Matrix3& F, bool want_tangent, StressResponse3& out) {
  const Matrix3 eps = 0.5 * (F + F.transpose()) - Matrix3::Identity();
  const double tr = eps.trace();
  out.energy = lame.mu * eps.squaredNorm() + 0.5 * lame.lambda * tr * tr;
  out.stress = 2.0 * lame.mu * eps + lame.lambda * tr * Matrix3::Identity();
  if (want_tangent) {
    fillTangent(
        [&](const Matrix3& dF) -> Matrix3 {
          return lame.mu * (dF + dF.transpose()) + lame.lambda * dF.trace() * Matrix3::Identity();
        },
        out);
  }
  return true;
}

}  // namespace

const char* materialLawName(MaterialLaw law) {
  const std::string_view name = kMaterialLaws.name(law);
  return name.empty() ? "unknown" : name.data();  // the table's names are string literals
}

std::optional<MaterialLaw> materialLawFromName(const std::string& name) {
  return kMaterialLaws.find(name);
}

Lame Lame::fromYoungPoisson(double youngs_modulus, double poisson_ratio) {
  IsotropicMaterial material;
  material.youngs_modulus = youngs_modulus;
  material.poisson_ratio = poisson_ratio;
  Lame lame;
  lame.mu = material.mu();
  lame.lambda = material.lambda();
  return lame;
}

bool evaluateMaterial3(MaterialLaw law, const Lame& lame, const Matrix3& F, bool want_tangent,
                       StressResponse3& out) {
  bool ok = false;
  switch (law) {
    case MaterialLaw::NeoHookean:
      ok = neoHookean(lame, F, want_tangent, out);
      break;
    case MaterialLaw::NeoHookeanIsochoric:
      ok = neoHookeanIsochoric(lame, F, want_tangent, out);
      break;
    case MaterialLaw::Corotational:
      ok = corotational(lame, F, want_tangent, out);
      break;
    case MaterialLaw::Linear:
      ok = linear(lame, F, want_tangent, out);
      break;
  }
  if (!ok || !std::isfinite(out.energy) || !out.stress.allFinite()) {
    out.energy = kInfinity;
    return false;
  }
  return true;
}

}  // namespace softafford::fem
