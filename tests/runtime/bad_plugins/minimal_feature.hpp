// A minimal feature used to fabricate broken plugin libraries for the loader tests.
#pragma once

#include "softafford/plugin.hpp"

namespace softafford::broken {

inline std::shared_ptr<const ParameterSchema> emptySchema() {
  return std::make_shared<ParameterSchema>();
}

class MinimalFeature final : public FeatureDescriptor {
 public:
  MinimalFeature(const Value&, const PluginContext&) {}
  void configure(int, int) override {}
  int size() const override { return 1; }
  std::vector<std::string> componentNames() const override { return {"zero"}; }
  Vector value(const Vector&) const override { return Vector::Zero(1); }
  Matrix jacobian(const Vector& s) const override { return Matrix::Zero(1, s.size()); }
  void setReference(const Vector&) override {}
  Vector target() const override { return Vector::Zero(1); }
  Vector weights() const override { return Vector::Ones(1); }
};

}  // namespace softafford::broken
