#include "fem_elastic_system.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>

#include "softafford/mesh_io.hpp"

namespace softafford::fem {

namespace {

template <int D>
using MatD = Eigen::Matrix<double, D, D>;

// Material response in the element's dimension.
template <int D>
struct Response {
  double energy = 0.0;
  MatD<D> stress;
  Eigen::Matrix<double, D * D, D * D> tangent;
};

bool evaluateLaw(const ElasticParameters& p, const Lame& lame, const MatD<3>& F, bool tangent,
                 Response<3>& out) {
  StressResponse3 r;
  const bool ok = evaluateMaterial3(p.law, lame, F, tangent, r);
  out.energy = r.energy;
  out.stress = r.stress;
  out.tangent = r.tangent;
  return ok;
}

bool evaluateLaw(const ElasticParameters& p, const Lame& lame, const MatD<2>& F, bool tangent,
                 Response<2>& out) {
  StressResponse2 r;
  const bool ok = evaluateMaterial2(p.law, lame, p.plane, F, tangent, r);
  out.energy = r.energy;
  out.stress = r.stress;
  out.tangent = r.tangent;
  return ok;
}

}  // namespace

ElasticSystem::ElasticSystem(const Mesh& mesh, const ElasticParameters& parameters)
    : dimension_(mesh.dimension),
      node_count_(mesh.nodeCount()),
      parameters_(parameters),
      lame_(Lame::fromYoungPoisson(parameters.youngs_modulus, parameters.poisson_ratio)),
      rest_(mesh.rest),
      elements_(mesh.elements) {
  const std::string what = "fem: mesh '" + mesh.source + "'";
  if (mesh.isSurface())
    throw MeshError(what +
                    ": triangle surfaces in 3D (membranes) are not supported; use "
                    "planar triangles (d = 2) or tetrahedra");
  const bool tets = mesh.element_type == ElementType::Tetrahedron;
  if ((tets && dimension_ != 3) || (!tets && dimension_ != 2))
    throw MeshError(what + ": element type does not match the dimension");
  if (elements_.rows() == 0) throw MeshError(what + ": no elements");
  if (elements_.cols() != dimension_ + 1)
    throw MeshError(what + ": elements need " + std::to_string(dimension_ + 1) + " nodes");
  if (!parameters.withinBounds())
    throw std::invalid_argument(std::string("fem: need ") + kMaterialBounds);

  const Vector& X = mesh.rest;
  // Tolerance for degeneracy, relative to the mesh size.
  double extent = 0.0;
  for (int k = 0; k < dimension_; ++k) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < node_count_; ++i) {
      lo = std::min(lo, X(dimension_ * i + k));
      hi = std::max(hi, X(dimension_ * i + k));
    }
    extent = std::max(extent, hi - lo);
  }
  const int d = dimension_;
  shape_gradients_.resize(elements_.rows());
  volumes_.resize(elements_.rows());
  nodal_mass_ = Vector::Zero(node_count_);
  for (int e = 0; e < elements_.rows(); ++e) {
    for (int a = 0; a <= d; ++a) {
      const int node = elements_(e, a);
      if (node < 0 || node >= node_count_)
        throw MeshError(what + ": element " + std::to_string(e) + " has node index " +
                        std::to_string(node) + " out of range");
    }
    Eigen::MatrixXd Dm(d, d);
    for (int a = 1; a <= d; ++a)
      Dm.col(a - 1) = X.segment(d * elements_(e, a), d) - X.segment(d * elements_(e, 0), d);
    const double det = Dm.determinant();
    const double tiny = 1e-12 * std::pow(extent, d);
    if (!(std::abs(det) > tiny))
      throw MeshError(what + ": element " + std::to_string(e) + " is degenerate");
    if (det < 0.0)
      throw MeshError(what + ": element " + std::to_string(e) +
                      " is inverted (negative orientation)");
    const Eigen::MatrixXd Dinv = Dm.inverse();
    Eigen::Matrix<double, 4, 3> b = Eigen::Matrix<double, 4, 3>::Zero();
    for (int a = 1; a <= d; ++a) b.block(a, 0, 1, d) = Dinv.row(a - 1);
    b.block(0, 0, 1, d) = -Dinv.colwise().sum();
    shape_gradients_[e] = b;
    volumes_[e] = d == 2 ? 0.5 * det * parameters.thickness : det / 6.0;
    for (int a = 0; a <= d; ++a)
      nodal_mass_(elements_(e, a)) += parameters.density * volumes_[e] / (d + 1);
  }
  // Round-off floor: a position error delta gives |dF| <= delta |b| and element forces
  // V |C| |dF| |b| with |C| <= 2 mu + 3 |lambda| (at small strain).
  position_roundoff_ = std::numeric_limits<double>::epsilon() * X.cwiseAbs().maxCoeff();
  const double modulus = 2.0 * lame_.mu + 3.0 * std::abs(lame_.lambda);
  double sum = 0.0, volume = 0.0;
  for (int e = 0; e < elements_.rows(); ++e) {
    sum += std::pow(volumes_[e] * modulus * shape_gradients_[e].squaredNorm(), 2);
    volume += volumes_[e];
  }
  roundoff_force_ = position_roundoff_ * std::sqrt(sum);
  energy_roundoff_ = 32.0 * std::numeric_limits<double>::epsilon() * modulus * volume;
}

double ElasticSystem::elementMeasure(int e) const {
  return dimension_ == 2 ? volumes_[e] / parameters_.thickness : volumes_[e];
}

Eigen::MatrixXd ElasticSystem::deformationGradient(const Vector& q, int e) const {
  const int d = dimension_;
  // From displacements, not positions: F - I is then accurate even for tiny strains.
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(d, d);
  for (int a = 0; a <= d; ++a) {
    const int offset = d * elements_(e, a);
    F += (q.segment(offset, d) - rest_.segment(offset, d)) * shape_gradients_[e].block(a, 0, 1, d);
  }
  return F;
}

ElasticEvaluation ElasticSystem::evaluate(const Vector& q, Vector* gradient,
                                          std::vector<Triplet>* hessian) const {
  return dimension_ == 2 ? evaluateDim<2>(q, gradient, hessian)
                         : evaluateDim<3>(q, gradient, hessian);
}

template <int D>
ElasticEvaluation ElasticSystem::evaluateDim(const Vector& q, Vector* gradient,
                                             std::vector<Triplet>* hessian) const {
  constexpr int N = D + 1;
  constexpr int K = D * N;
  ElasticEvaluation result;
  Vector absolute_force;
  if (gradient) {
    gradient->setZero(dofCount());
    absolute_force.setZero(dofCount());
  }
  if (hessian) {
    hessian->clear();
    hessian->reserve(static_cast<size_t>(elements_.rows()) * K * K);
  }
  Response<D> response;
  for (int e = 0; e < elements_.rows(); ++e) {
    const Eigen::Matrix<double, N, D> b = shape_gradients_[e].template topLeftCorner<N, D>();
    // From displacements, not positions: F - I is then accurate even for tiny strains.
    MatD<D> F = MatD<D>::Identity();
    for (int a = 0; a < N; ++a) {
      const int offset = D * elements_(e, a);
      F += (q.template segment<D>(offset) - rest_.template segment<D>(offset)) * b.row(a);
    }
    if (!evaluateLaw(parameters_, lame_, F, hessian != nullptr, response)) {
      result.admissible = false;
      result.bad_element = e;
      result.energy = std::numeric_limits<double>::infinity();
      return result;
    }
    const double V = volumes_[e];
    result.energy += V * response.energy;
    if (gradient) {
      for (int a = 0; a < N; ++a) {
        const Eigen::Matrix<double, D, 1> f = V * response.stress * b.row(a).transpose();
        gradient->template segment<D>(D * elements_(e, a)) += f;
        absolute_force.template segment<D>(D * elements_(e, a)) += f.cwiseAbs();
      }
    }
    if (hessian) {
      // B maps the element's node-major DoFs to vec(F) (column-major).
      Eigen::Matrix<double, D * D, K> B = Eigen::Matrix<double, D * D, K>::Zero();
      for (int a = 0; a < N; ++a)
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D; ++j) B(i + D * j, D * a + i) = b(a, j);
      Eigen::Matrix<double, K, K> Ke = V * B.transpose() * response.tangent * B;
      Ke = 0.5 * (Ke + Ke.transpose()).eval();
      for (int a = 0; a < N; ++a)
        for (int c = 0; c < N; ++c)
          for (int i = 0; i < D; ++i)
            for (int k = 0; k < D; ++k)
              hessian->emplace_back(D * elements_(e, a) + i, D * elements_(e, c) + k,
                                    Ke(D * a + i, D * c + k));
    }
  }
  if (gradient) result.force_scale = absolute_force.norm();
  return result;
}

template ElasticEvaluation ElasticSystem::evaluateDim<2>(const Vector&, Vector*,
                                                         std::vector<Triplet>*) const;
template ElasticEvaluation ElasticSystem::evaluateDim<3>(const Vector&, Vector*,
                                                         std::vector<Triplet>*) const;

}  // namespace softafford::fem
