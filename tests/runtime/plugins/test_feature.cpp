// Test-only FeatureDescriptor: kappa = all marker positions, target = s0 + offset.
#include "softafford/plugin.hpp"

namespace softafford::testing_plugins {
namespace {

std::shared_ptr<const ParameterSchema> schema() {
  auto s = std::make_shared<ParameterSchema>();
  s->realVector("offset", 2, 3)
      .unit("m")
      .defaultValue(std::vector<double>{0.01, 0.0})
      .lengthInDimensions()
      .doc("target displacement of every marker (d numbers; the core checks the length)");
  s->integer("expect_markers").defaultValue(-1).doc("if >= 0, the marker count required");
  return s;
}

class PointsFeature final : public FeatureDescriptor {
 public:
  PointsFeature(const Value& params, const PluginContext&)
      : params_(params),
        offset_(params.getVector("offset")),
        expect_(static_cast<int>(params.getInt("expect_markers"))) {}
  void configure(int dimension, int marker_count) override {
    if (expect_ >= 0 && marker_count != expect_)
      throw params_.errorAt("expect_markers",
                            "test_feature needs " + std::to_string(expect_) +
                                " markers, the pipeline has " + std::to_string(marker_count),
                            "test_feature");
    d_ = dimension, e_ = marker_count;
  }
  int size() const override { return d_ * e_; }
  std::vector<std::string> componentNames() const override {
    std::vector<std::string> names;
    for (int i = 0; i < d_ * e_; ++i) names.push_back("s" + std::to_string(i));
    return names;
  }
  Vector value(const Vector& s) const override { return s; }
  Matrix jacobian(const Vector& s) const override { return Matrix::Identity(s.size(), s.size()); }
  void setReference(const Vector& s0) override { reference_ = s0; }
  Vector target() const override { return reference_ + offset_.replicate(e_, 1); }
  Vector weights() const override { return Vector::Ones(d_ * e_); }
  bool targetMarkerPositions(Vector& positions, std::vector<bool>& used) const override {
    positions = target();
    used.assign(e_, true);
    return true;
  }

 private:
  Value params_;
  Vector offset_, reference_;
  int expect_, d_ = 2, e_ = 0;
};

}  // namespace
}  // namespace softafford::testing_plugins

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, softafford::testing_plugins::PointsFeature,
                  "test_feature", "0.1.0", "test only: kappa = marker positions",
                  softafford::testing_plugins::schema)
