// Example feature plugin: the area enclosed by a polygon of markers.
//
// kappa (one component, m^2):
//   2D: the signed (shoelace) area 1/2 sum_i (x_i y_{i+1} - x_{i+1} y_i), positive when the
//       markers run counter-clockwise; smooth everywhere.
//   3D: the length of the vector area V = 1/2 sum_i s_i x s_{i+1} (the area of a planar
//       polygon, of its projection onto its best plane otherwise); its derivative is undefined
//       at V = 0, so jacobian() throws RuntimeFault there.
// Target: `target` (m^2), else target_factor times the initial area (at setReference).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <softafford/feature_descriptor.hpp>
#include <softafford/parameter_schema.hpp>
#include <softafford/plugin_context.hpp>
#include <softafford/value.hpp>

namespace example {

std::shared_ptr<const softafford::ParameterSchema> polygonAreaSchema();

class PolygonAreaFeature : public softafford::FeatureDescriptor {
 public:
  PolygonAreaFeature(const softafford::Value& params, const softafford::PluginContext& context);

  void configure(int dimension, int marker_count) override;
  int size() const override { return 1; }
  std::vector<std::string> componentNames() const override { return {"area"}; }
  softafford::Vector value(const softafford::Vector& s) const override;
  softafford::Matrix jacobian(const softafford::Vector& s) const override;
  /// Keeps the initial area, for target_factor.
  void setReference(const softafford::Vector& s0) override;
  softafford::Vector target() const override;
  softafford::Vector weights() const override { return weights_; }

 private:
  /// 3D only: the vector area V.
  softafford::Vector3 vectorArea(const softafford::Vector& s) const;

  softafford::Value params_;  // kept for errors anchored at its keys
  std::string name_;
  int dimension_ = 0, marker_count_ = 0;
  std::vector<int> polygon_;  // pipeline-marker positions, in polygon order
  softafford::Vector weights_;
  std::optional<double> initial_area_;  // m^2, from setReference()
};

}  // namespace example
