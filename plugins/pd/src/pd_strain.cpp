// Strain measures per element (with gradients w.r.t. q) and the total strain energy.
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

#include "pd_model.hpp"
#include "rotation_kernels.hpp"

namespace softafford::pd {

namespace {

struct StrainValue {
  double value = 0.0;
  Eigen::MatrixXd dF;  ///< d value / d F (d x K)
};

// Largest singular value with its singular vectors, and all singular values (>= 0).
void singular(const Eigen::MatrixXd& F, Eigen::VectorXd& s, Eigen::VectorXd& u1,
              Eigen::VectorXd& v1) {
  if (F.rows() == 2) {
    const Svd2 svd = signedSvd2(F);
    s = svd.s.cwiseAbs();
    u1 = svd.U.col(0);
    v1 = svd.V.col(0);
  } else if (F.cols() == 2) {
    const Svd32 svd = svd32(F);
    s = svd.s;
    u1 = svd.U.col(0);
    v1 = svd.V.col(0);
  } else {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(Eigen::Matrix3d(F),
                                          Eigen::ComputeFullU | Eigen::ComputeFullV);
    s = svd.singularValues();
    u1 = svd.matrixU().col(0);
    v1 = svd.matrixV().col(0);
  }
}

StrainValue evaluate(StrainMeasure measure, const Eigen::MatrixXd& F, bool gradient) {
  StrainValue out;
  switch (measure) {
    case StrainMeasure::AreaRatio: {
      if (F.rows() == F.cols()) {
        out.value = F.determinant();
        if (gradient) {
          if (F.rows() == 2) {
            out.dF.resize(2, 2);
            out.dF << F(1, 1), -F(1, 0), -F(0, 1), F(0, 0);
          } else {
            out.dF.resize(3, 3);
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) {
                const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
                out.dF(r, c) = F(r1, c1) * F(r2, c2) - F(r1, c2) * F(r2, c1);
              }
          }
        }
      } else {
        const Eigen::Matrix2d C = F.transpose() * F;
        out.value = std::sqrt(std::max(C.determinant(), 0.0));
        if (gradient) out.dF = out.value * F * C.inverse();
      }
      break;
    }
    case StrainMeasure::MaxStretch:
    case StrainMeasure::Green: {
      Eigen::VectorXd s, u1, v1;
      singular(F, s, u1, v1);
      const double smax = s(0);
      out.value = measure == StrainMeasure::MaxStretch ? smax : 0.5 * (smax * smax - 1.0);
      if (gradient) {
        out.dF = u1 * v1.transpose();
        if (measure == StrainMeasure::Green) out.dF *= smax;
      }
      break;
    }
  }
  return out;
}

}  // namespace

void PdModel::strain(StrainMeasure measure, Vector& per_element, SparseMatrix* gradient) const {
  const int d = mesh_.dimension, NN = mesh_.nodesPerElement(), K = built_.shapes.cols;
  const int E = mesh_.elementCount();
  per_element.resize(E);
  std::vector<Eigen::Triplet<double>> triplets;
  if (gradient) triplets.reserve(static_cast<size_t>(E) * NN * d);
  Eigen::MatrixXd Xe(NN, d);
  for (int e = 0; e < E; ++e) {
    for (int a = 0; a < NN; ++a) Xe.row(a) = q_.segment(d * mesh_.elements(e, a), d).transpose();
    const Eigen::Map<const Eigen::MatrixXd> G(
        built_.shapes.G.data() + static_cast<size_t>(e) * NN * K, NN, K);
    const Eigen::MatrixXd F = Xe.transpose() * G;
    const StrainValue s = evaluate(measure, F, gradient != nullptr);
    per_element(e) = s.value;
    if (gradient) {
      const Eigen::MatrixXd dX = G * s.dF.transpose();  // NN x d: d s / d x_{a, r}
      for (int a = 0; a < NN; ++a)
        for (int r = 0; r < d; ++r)
          triplets.emplace_back(e, d * mesh_.elements(e, a) + r, dX(a, r));
    }
  }
  if (gradient) {
    gradient->resize(E, q_.size());
    gradient->setFromTriplets(triplets.begin(), triplets.end());
  }
}

double PdModel::totalStrainEnergy() const {
  const int d = mesh_.dimension, NN = mesh_.nodesPerElement(), K = built_.shapes.cols;
  double total = 0.0;
  Eigen::MatrixXd Xe(NN, d);
  for (int e = 0; e < mesh_.elementCount(); ++e) {
    for (int a = 0; a < NN; ++a) Xe.row(a) = q_.segment(d * mesh_.elements(e, a), d).transpose();
    const Eigen::Map<const Eigen::MatrixXd> G(
        built_.shapes.G.data() + static_cast<size_t>(e) * NN * K, NN, K);
    Eigen::VectorXd s, u1, v1;
    singular(Xe.transpose() * G, s, u1, v1);
    total += 0.5 * built_.shapes.measure[e] * (s.array() - 1.0).square().sum();
  }
  return total;
}

}  // namespace softafford::pd
