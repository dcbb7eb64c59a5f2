// Strain measures of the FEM model (the same definitions as strain.hpp) and their gradients.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "fem_elastic_system.hpp"

namespace softafford::fem {

namespace {

// Cofactor matrix of F (d/dF det F), valid also for singular F.
Eigen::MatrixXd cofactor(const Eigen::MatrixXd& F) {
  Eigen::MatrixXd C(F.rows(), F.cols());
  if (F.rows() == 2) {
    C << F(1, 1), -F(1, 0), -F(0, 1), F(0, 0);
    return C;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      C(i, j) = F(i1, j1) * F(i2, j2) - F(i1, j2) * F(i2, j1);
    }
  return C;
}

// Value of the measure at F and its derivative with respect to F.
double measureAndDerivative(StrainMeasure measure, const Eigen::MatrixXd& F, Eigen::MatrixXd* dF) {
  switch (measure) {
    case StrainMeasure::AreaRatio:
      if (dF) *dF = cofactor(F);
      return F.determinant();
    case StrainMeasure::MaxStretch: {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
      if (dF) *dF = svd.matrixU().col(0) * svd.matrixV().col(0).transpose();
      return svd.singularValues()(0);
    }
    case StrainMeasure::Green: {
      const Eigen::MatrixXd E =
          0.5 * (F.transpose() * F - Eigen::MatrixXd::Identity(F.rows(), F.cols()));
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(E);
      const Eigen::VectorXd w = eig.eigenvectors().col(F.rows() - 1);  // ascending order
      if (dF) *dF = F * w * w.transpose();
      return eig.eigenvalues()(F.rows() - 1);
    }
  }
  return 0.0;
}

}  // namespace

void ElasticSystem::strain(const Vector& q, StrainMeasure measure, Vector& per_element,
                           SparseMatrix* gradient) const {
  const int d = dimension_;
  per_element.resize(elementCount());
  std::vector<Triplet> triplets;
  if (gradient) triplets.reserve(static_cast<size_t>(elementCount()) * d * (d + 1));
  Eigen::MatrixXd dF;
  for (int e = 0; e < elementCount(); ++e) {
    const Eigen::MatrixXd F = deformationGradient(q, e);
    per_element(e) = measureAndDerivative(measure, F, gradient ? &dF : nullptr);
    if (!gradient) continue;
    for (int a = 0; a <= d; ++a) {
      const Eigen::VectorXd g = dF * shape_gradients_[e].block(a, 0, 1, d).transpose();
      for (int k = 0; k < d; ++k) triplets.emplace_back(e, d * elements_(e, a) + k, g(k));
    }
  }
  if (gradient) {
    gradient->resize(elementCount(), dofCount());
    gradient->setFromTriplets(triplets.begin(), triplets.end());
  }
}

double ElasticSystem::totalStrainEnergy(const Vector& q) const {
  double total = 0.0;
  for (int e = 0; e < elementCount(); ++e) {
    const Eigen::VectorXd s =
        Eigen::JacobiSVD<Eigen::MatrixXd>(deformationGradient(q, e)).singularValues();
    total += 0.5 * elementMeasure(e) * (s.array() - 1.0).square().sum();
  }
  return total;
}

}  // namespace softafford::fem
