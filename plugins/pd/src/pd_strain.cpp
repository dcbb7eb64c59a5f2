// Strain measures per element (with gradients w.r.t. q) and the total strain energy.
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "pd_model.hpp"
#include "rotation_kernels.hpp"

namespace softafford::pd {

namespace {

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

// The measure at F (D x K, fixed size) and, if `dF`, its derivative d value / d F (D x K).
template <int D, int K>
double evaluate(StrainMeasure measure, const Eigen::Matrix<double, D, K>& F,
                Eigen::Matrix<double, D, K>* dF) {
  switch (measure) {
    case StrainMeasure::AreaRatio: {
      if constexpr (D == K) {
        if (dF) {
          if constexpr (D == 2) {
            *dF << F(1, 1), -F(1, 0), -F(0, 1), F(0, 0);
          } else {
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) {
                const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
                (*dF)(r, c) = F(r1, c1) * F(r2, c2) - F(r1, c2) * F(r2, c1);
              }
          }
        }
        return F.determinant();
      } else {
        const Eigen::Matrix2d C = F.transpose() * F;
        const double value = std::sqrt(std::max(C.determinant(), 0.0));
        if (dF) *dF = value * F * C.inverse();
        return value;
      }
    }
    case StrainMeasure::MaxStretch:
    case StrainMeasure::Green: {
      Eigen::VectorXd s, u1, v1;
      singular(Eigen::MatrixXd(F), s, u1, v1);
      const double smax = s(0);
      if (dF) {
        *dF = u1 * v1.transpose();
        if (measure == StrainMeasure::Green) *dF *= smax;
      }
      return measure == StrainMeasure::MaxStretch ? smax : 0.5 * (smax * smax - 1.0);
    }
  }
  return 0.0;
}

// Per-element strain of an NN-node element kind with D coordinates and K shape columns.
template <int D, int K, int NN>
void strainOf(const Mesh& mesh, const Vector& q, const ElementShapes& shapes, StrainMeasure measure,
              Vector& per_element, SparseMatrix* gradient) {
  const int E = mesh.elementCount();
  per_element.resize(E);
  std::vector<Eigen::Triplet<double>> triplets;
  if (gradient) triplets.reserve(static_cast<size_t>(E) * NN * D);
  Eigen::Matrix<double, NN, D> Xe;
  Eigen::Matrix<double, D, K> dF;
  for (int e = 0; e < E; ++e) {
    for (int a = 0; a < NN; ++a) Xe.row(a) = q.segment<D>(D * mesh.elements(e, a)).transpose();
    const Eigen::Map<const Eigen::Matrix<double, NN, K>> G(shapes.G.data() +
                                                           static_cast<size_t>(e) * NN * K);
    const Eigen::Matrix<double, D, K> F = Xe.transpose() * G;
    per_element(e) = evaluate<D, K>(measure, F, gradient ? &dF : nullptr);
    if (gradient) {
      const Eigen::Matrix<double, NN, D> dX = G * dF.transpose();  // d s / d x_{a, r}
      for (int a = 0; a < NN; ++a)
        for (int r = 0; r < D; ++r) triplets.emplace_back(e, D * mesh.elements(e, a) + r, dX(a, r));
    }
  }
  if (gradient) {
    gradient->resize(E, q.size());
    gradient->setFromTriplets(triplets.begin(), triplets.end());
  }
}

}  // namespace

void PdModel::strain(StrainMeasure measure, Vector& per_element, SparseMatrix* gradient) const {
  const int d = mesh_.dimension, NN = mesh_.nodesPerElement(), K = built_.shapes.cols;
  if (d == 2 && NN == 3 && K == 2) {
    strainOf<2, 2, 3>(mesh_, q_, built_.shapes, measure, per_element, gradient);
  } else if (d == 3 && NN == 3 && K == 2) {
    strainOf<3, 2, 3>(mesh_, q_, built_.shapes, measure, per_element, gradient);
  } else if (d == 3 && NN == 4 && K == 3) {
    strainOf<3, 3, 4>(mesh_, q_, built_.shapes, measure, per_element, gradient);
  } else {
    throw RuntimeFault("pd: no strain measure for elements of " + std::to_string(NN) +
                       " nodes with " + std::to_string(K) + " shape columns in " +
                       std::to_string(d) + "D");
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
