// Test-only DeformationModel: the toy linear tissue (see toy_tissue.hpp).
#include <Eigen/Dense>

#include "softafford/plugin.hpp"
#include "state_holding_model.hpp"
#include "toy_tissue.hpp"

namespace softafford::testing_plugins {
namespace {

std::shared_ptr<const ParameterSchema> schema() {
  auto s = std::make_shared<ParameterSchema>();
  s->real("size").unit("m").defaultValue(0.1).greaterThan(0).doc("edge of the square");
  s->integer("cells").defaultValue(4).range(1, 50).doc("grid cells per edge");
  s->real("radius").unit("m").defaultValue(0.05).greaterThan(0).doc("influence radius");
  s->real("gain").defaultValue(1.0).greaterThan(0).doc("scale of the influence");
  s->real("jacobian_error")
      .defaultValue(0.0)
      .doc("relative error deliberately put into jacobian() and the VJP (check-model must fail)");
  return s;
}

class ToyModel final : public test_support::StateHoldingModel {
 public:
  ToyModel(const Value& params, const PluginContext& context)
      : StateHoldingModel(toyGrid(params.getReal("size"), static_cast<int>(params.getInt("cells"))),
                          {}, context.dt),
        radius_(params.getReal("radius")),
        gain_(params.getReal("gain")),
        jacobian_error_(params.getReal("jacobian_error")) {}
  void setContacts(const NodeList& nodes) override {
    for (int node : nodes)
      if (node < 0 || node >= mesh_.nodeCount()) throw RuntimeFault("contact node out of range");
    contacts_ = nodes;
    Vector c(2 * nodes.size());
    for (std::size_t j = 0; j < nodes.size(); ++j) c.segment(2 * j, 2) = mesh_.node(nodes[j]);
    J_ = toyJacobian(mesh_, c, radius_, gain_);
    // Contact nodes follow their own command exactly.
    for (std::size_t j = 0; j < nodes.size(); ++j)
      for (int k = 0; k < 2; ++k) {
        J_.row(2 * nodes[j] + k).setZero();
        J_(2 * nodes[j] + k, 2 * j + k) = 1.0;
      }
  }
  SolveReport step(const Vector& action) override { return solveStatic(action); }
  SolveReport solveStatic(const Vector& action) override {
    const Vector dq = J_ * action;
    v_ = dq / dt_;
    q_ += dq;
    return {1, 0.0, true, "toy-linear", ""};
  }
  SolveReport jacobian(JacobianMode, Matrix& J) override {
    J = (1.0 + jacobian_error_) * J_;
    return {0, 0.0, true, "toy-linear", ""};
  }
  SolveReport vectorJacobianProduct(JacobianMode, const Vector& g, Vector& out) override {
    out = (1.0 + jacobian_error_) * (J_.transpose() * g);
    return {0, 0.0, true, "toy-linear", ""};
  }
  void strain(StrainMeasure, Vector& per_element, SparseMatrix* gradient) const override {
    per_element.resize(mesh_.elementCount());
    for (int e = 0; e < mesh_.elementCount(); ++e) {
      Eigen::Matrix2d Dm, Ds;
      for (int k = 0; k < 2; ++k) {
        Dm.col(k) = mesh_.node(mesh_.elements(e, k + 1)) - mesh_.node(mesh_.elements(e, 0));
        Ds.col(k) =
            q_.segment(2 * mesh_.elements(e, k + 1), 2) - q_.segment(2 * mesh_.elements(e, 0), 2);
      }
      per_element[e] = (Ds * Dm.inverse()).determinant();
    }
    if (gradient) gradient->resize(mesh_.elementCount(), q_.size());  // not used by tests
  }
  double totalStrainEnergy() const override { return 0.0; }

 private:
  double radius_, gain_, jacobian_error_;
  Matrix J_;
};

}  // namespace
}  // namespace softafford::testing_plugins

SOFTAFFORD_PLUGIN(softafford::DeformationModel, softafford::testing_plugins::ToyModel, "test_model",
                  "0.1.0", "test only: linear toy tissue with an exact Jacobian",
                  softafford::testing_plugins::schema)
