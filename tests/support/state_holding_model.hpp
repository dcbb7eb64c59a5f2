// Base of the test doubles of DeformationModel: it holds the mesh, the fixed and contact
// nodes, the time step and the state (q, v; d*n entries, m and m/s), so that a double only
// writes its solves, Jacobians and strains. reset() returns to the rest positions at rest.
#pragma once

#include <utility>

#include "softafford/deformation_model.hpp"

namespace softafford::test_support {

class StateHoldingModel : public DeformationModel {
 public:
  StateHoldingModel(Mesh mesh, NodeList fixed, double dt)
      : mesh_(std::move(mesh)), fixed_(std::move(fixed)), dt_(dt) {
    StateHoldingModel::reset();
  }

  const Mesh& mesh() const override { return mesh_; }
  double timeStep() const override { return dt_; }
  const NodeList& fixedNodes() const override { return fixed_; }
  void setContacts(const NodeList& nodes) override { contacts_ = nodes; }
  const NodeList& contactNodes() const override { return contacts_; }
  void reset() override {
    q_ = mesh_.rest;
    v_ = Vector::Zero(q_.size());
  }
  const Vector& positions() const override { return q_; }
  const Vector& velocities() const override { return v_; }
  void setState(const Vector& q, const Vector& v) override {
    q_ = q;
    v_ = v;
  }

 protected:
  Mesh mesh_;
  NodeList fixed_, contacts_;
  double dt_;
  Vector q_, v_;
};

}  // namespace softafford::test_support
