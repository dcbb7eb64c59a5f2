// FemModel: state, DoF layout, assembly, Jacobians. The nonlinear solves are in
// fem_newton.cpp.
#include "fem_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "softafford/config_error.hpp"
#include "softafford/contact_nodes.hpp"
#include "softafford/serial_linear_algebra.hpp"

namespace softafford::fem {

namespace {

ConfigError contactError(const std::string& message) {
  Diagnostic diagnostic;
  diagnostic.key_path = "contacts";
  diagnostic.plugin = "fem";
  diagnostic.message = message;
  return ConfigError(diagnostic);
}

}  // namespace

FemModel::FemModel(Mesh mesh, FemSettings settings)
    : mesh_(std::move(mesh)), settings_(std::move(settings)), elastic_(mesh_, settings_.elastic) {
  const int d = mesh_.dimension;
  if (!(settings_.dt > 0.0) || !std::isfinite(settings_.dt))
    throw std::invalid_argument("fem: the time step dt must be > 0");
  if (settings_.gravity.size() != 0 && settings_.gravity.size() != d)
    throw std::invalid_argument("fem: gravity needs " + std::to_string(d) + " components");
  if (settings_.gravity.size() == 0) settings_.gravity = Vector::Zero(d);
  if (!(settings_.newton.tolerance > 0.0) || settings_.newton.max_iterations < 1)
    throw std::invalid_argument("fem: need newton tolerance > 0 and max_iterations >= 1");
  std::sort(settings_.fixed.begin(), settings_.fixed.end());
  settings_.fixed.erase(std::unique(settings_.fixed.begin(), settings_.fixed.end()),
                        settings_.fixed.end());
  for (int node : settings_.fixed)
    if (node < 0 || node >= mesh_.nodeCount())
      throw std::invalid_argument("fem: fixed node " + std::to_string(node) + " out of range");
  nodal_loads_ = assembleLoads(mesh_, settings_.elastic.thickness, settings_.loads);
  cholesky_.cholmod().print = 0;  // "not positive definite" is handled, not printed
  q_ = mesh_.rest;
  v_ = Vector::Zero(q_.size());
  buildDofMaps();
}

FemModel::~FemModel() = default;

void FemModel::buildDofMaps() {
  const int d = mesh_.dimension;
  const int dofs = d * mesh_.nodeCount();
  free_index_.assign(dofs, 0);
  contact_index_.assign(dofs, -1);
  for (int node : settings_.fixed)
    for (int k = 0; k < d; ++k) free_index_[d * node + k] = -1;
  for (size_t j = 0; j < contacts_.size(); ++j)
    for (int k = 0; k < d; ++k) {
      free_index_[d * contacts_[j] + k] = -1;
      contact_index_[d * contacts_[j] + k] = d * static_cast<int>(j) + k;
    }
  free_dofs_.clear();
  for (int dof = 0; dof < dofs; ++dof)
    if (free_index_[dof] == 0) {
      free_index_[dof] = static_cast<int>(free_dofs_.size());
      free_dofs_.push_back(dof);
    }
  pattern_analysed_ = false;
  lu_.reset();
}

void FemModel::setContacts(const NodeList& nodes) {
  if (const auto problem = findContactNodeProblem(nodes, mesh_.nodeCount(), settings_.fixed))
    throw contactError(problem->message());
  contacts_ = nodes;
  buildDofMaps();
}

void FemModel::reset() {
  q_ = mesh_.rest;
  v_.setZero(q_.size());
}

void FemModel::setState(const Vector& q, const Vector& v) {
  if (q.size() != q_.size() || v.size() != v_.size())
    throw RuntimeFault("fem: setState needs vectors of size " + std::to_string(q_.size()));
  if (!q.allFinite() || !v.allFinite()) throw RuntimeFault("fem: setState given NaN or Inf");
  q_ = q;
  v_ = v;
}

void FemModel::setNodalLoads(const Vector& f) {
  if (f.size() != q_.size())
    throw std::invalid_argument("fem: nodal loads need size " + std::to_string(q_.size()));
  nodal_loads_ = f;
}

Vector FemModel::externalForce() const {
  const int d = mesh_.dimension;
  Vector f = nodal_loads_;
  const Vector& mass = elastic_.nodalMass();
  for (int i = 0; i < mesh_.nodeCount(); ++i) f.segment(d * i, d) += mass(i) * settings_.gravity;
  return load_scale_ * f;
}

double FemModel::elasticEnergy() const {
  return elastic_.evaluate(q_, nullptr, nullptr).energy;
}

void FemModel::strain(StrainMeasure measure, Vector& per_element, SparseMatrix* gradient) const {
  elastic_.strain(q_, measure, per_element, gradient);
}

double FemModel::totalStrainEnergy() const {
  return elastic_.totalStrainEnergy(q_);
}

double FemModel::potential(const Vector& q, const Vector* inertia_target, bool& admissible) const {
  const ElasticEvaluation elastic = elastic_.evaluate(q, nullptr, nullptr);
  admissible = elastic.admissible;
  if (!admissible) return elastic.energy;
  double value = elastic.energy - externalForce().dot(q - mesh_.rest);
  if (inertia_target) {
    const int d = mesh_.dimension;
    const double h2 = settings_.dt * settings_.dt;
    const Vector& mass = elastic_.nodalMass();
    for (int i = 0; i < mesh_.nodeCount(); ++i)
      value += 0.5 * mass(i) / h2 * (q - *inertia_target).segment(d * i, d).squaredNorm();
  }
  return value;
}

void FemModel::assemble(const Vector& q, const Vector* inertia_target, bool hessian,
                        Assembly& out) const {
  const int d = mesh_.dimension;
  std::vector<Triplet> triplets;
  out.elastic = elastic_.evaluate(q, &out.gradient, hessian ? &triplets : nullptr);
  if (!out.elastic.admissible) {
    out.potential = out.elastic.energy;
    return;
  }
  const Vector f = externalForce();
  const double work = f.dot(q - mesh_.rest);
  out.potential = out.elastic.energy - work;
  out.potential_magnitude = std::abs(out.elastic.energy) + std::abs(work);
  out.force_magnitude = out.elastic.force_scale + f.norm();
  out.gradient -= f;
  const double h2 = settings_.dt * settings_.dt;
  const Vector& mass = elastic_.nodalMass();
  if (inertia_target) {
    double kinetic = 0.0, inertia_force2 = 0.0;
    for (int i = 0; i < mesh_.nodeCount(); ++i) {
      const auto delta = (q - *inertia_target).segment(d * i, d);
      kinetic += 0.5 * mass(i) / h2 * delta.squaredNorm();
      inertia_force2 += std::pow(mass(i) / h2, 2) * delta.squaredNorm();
      out.gradient.segment(d * i, d) += mass(i) / h2 * delta;
    }
    out.potential += kinetic;
    out.potential_magnitude += kinetic;
    out.force_magnitude += std::sqrt(inertia_force2);
  }
  if (!hessian) return;
  const int free_count = static_cast<int>(free_dofs_.size());
  std::vector<Triplet> ff, fc;
  ff.reserve(triplets.size() + free_count);
  for (const Triplet& t : triplets) {
    const int r = free_index_[t.row()];
    if (r < 0) continue;
    const int c = free_index_[t.col()];
    if (c >= 0) {
      if (r >= c) ff.emplace_back(r, c, t.value());  // lower triangle (symmetric)
    } else if (contact_index_[t.col()] >= 0) {
      fc.emplace_back(r, contact_index_[t.col()], t.value());
    }
  }
  // The mass entries are always present so that the pattern does not depend on the mode.
  for (int r = 0; r < free_count; ++r)
    ff.emplace_back(r, r, inertia_target ? mass(free_dofs_[r] / d) / h2 : 0.0);
  out.hff.resize(free_count, free_count);
  out.hff.setFromTriplets(ff.begin(), ff.end());
  out.hfc.resize(free_count, d * static_cast<int>(contacts_.size()));
  out.hfc.setFromTriplets(fc.begin(), fc.end());
}

bool FemModel::factorize(const SparseMatrix& hff) {
  const SerialLinearAlgebra serial;  // CHOLMOD's and OpenBLAS' teams oversubscribe the cores
  if (!pattern_analysed_) {
    cholesky_.analyzePattern(hff);
    pattern_analysed_ = true;
  }
  cholesky_.factorize(hff);
  return cholesky_.info() == Eigen::Success;
}

double FemModel::factorizeForDescent(const SparseMatrix& hff) {
  if (factorize(hff)) return 0.0;
  Vector scale = hff.diagonal().cwiseAbs();
  const double mean = scale.mean();
  if (!(mean > 0.0)) return -1.0;
  scale = scale.cwiseMax(1e-3 * mean);
  SparseMatrix shifted;
  for (double tau = 1e-8; tau <= 1e4; tau *= 10.0) {
    shifted = hff;
    for (Index i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) += tau * scale(i);
    if (factorize(shifted)) return tau;
  }
  return -1.0;
}

bool FemModel::inertiaFor(JacobianMode mode) const {
  return mode == JacobianMode::Step && settings_.mode == StepMode::Dynamic;
}

SolveReport FemModel::linearise(bool inertia, Assembly& assembly) {
  SolveReport report;
  report.iterations = 1;
  const Vector target = q_;  // only H matters here: the inertia term's Hessian is M/h^2
  assemble(q_, inertia ? &target : nullptr, true, assembly);
  if (!assembly.elastic.admissible)
    throw RuntimeFault("fem: the current state is inadmissible (element " +
                       std::to_string(assembly.elastic.bad_element) + " is inverted); no Jacobian");
  lu_.reset();
  if (assembly.hff.rows() == 0) {
    report.method = "direct";
    return report;
  }
  if (factorize(assembly.hff)) {
    report.method = "cholmod";
    return report;
  }
  // Not positive definite (unstable equilibrium or singular): exact solve by sparse LU.
  const SparseMatrix full = assembly.hff.selfadjointView<Eigen::Lower>();
  lu_ = std::make_unique<Eigen::SparseLU<SparseMatrix>>();
  lu_->compute(full);
  report.method = "sparse-lu";
  if (lu_->info() != Eigen::Success) {
    report.converged = false;
    report.message =
        "fem: the tangent of the free DoFs is singular (are there enough fixed or "
        "contact nodes?)";
  }
  return report;
}

Matrix FemModel::solveFree(const Matrix& B) {
  if (B.rows() == 0) return B;
  if (lu_) return lu_->solve(B);
  const SerialLinearAlgebra serial;
  return cholesky_.solve(B);
}

SolveReport FemModel::jacobian(JacobianMode mode, Matrix& J) {
  const int columns = mesh_.dimension * contactCount();
  J.setZero(q_.size(), columns);
  Assembly assembly;
  SolveReport report = linearise(inertiaFor(mode), assembly);
  for (int dof = 0; dof < static_cast<int>(contact_index_.size()); ++dof)
    if (contact_index_[dof] >= 0) J(dof, contact_index_[dof]) = 1.0;
  if (!report.converged || columns == 0 || free_dofs_.empty()) return report;
  const Matrix rhs = -Matrix(assembly.hfc);
  const Matrix X = solveFree(rhs);
  if (!X.allFinite()) {
    report.converged = false;
    report.message = "fem: the Jacobian solve produced NaN";
    return report;
  }
  for (size_t r = 0; r < free_dofs_.size(); ++r) J.row(free_dofs_[r]) = X.row(r);
  const SparseMatrix hff = assembly.hff.selfadjointView<Eigen::Lower>();
  report.residual = (hff * X - rhs).norm() / std::max(rhs.norm(), 1e-300);
  return report;
}

SolveReport FemModel::vectorJacobianProduct(JacobianMode mode, const Vector& dL_dq, Vector& dL_da) {
  const int d = mesh_.dimension;
  if (dL_dq.size() != q_.size())
    throw RuntimeFault("fem: dL/dq needs size " + std::to_string(q_.size()));
  dL_da.setZero(d * contactCount());
  Assembly assembly;
  SolveReport report = linearise(inertiaFor(mode), assembly);
  for (int dof = 0; dof < static_cast<int>(contact_index_.size()); ++dof)
    if (contact_index_[dof] >= 0) dL_da(contact_index_[dof]) += dL_dq(dof);
  if (!report.converged || free_dofs_.empty() || dL_da.size() == 0) return report;
  Matrix g(free_dofs_.size(), 1);
  for (size_t r = 0; r < free_dofs_.size(); ++r) g(r, 0) = dL_dq(free_dofs_[r]);
  const Matrix z = solveFree(g);  // H symmetric: the adjoint solve uses H_ff itself
  dL_da -= assembly.hfc.transpose() * z.col(0);
  return report;
}

std::string FemModel::convergeForwardSolves(double) {
  NewtonSettings& newton = settings_.newton;
  newton.tolerance = std::min(newton.tolerance, 1e-12);
  newton.max_iterations = std::max(newton.max_iterations, 100);
  newton.line_search = true;
  char text[160];
  std::snprintf(text, sizeof text,
                "newton with line search, relative residual %.3g (or round-off), at most %d "
                "iterations",
                newton.tolerance, newton.max_iterations);
  return text;
}

}  // namespace softafford::fem
