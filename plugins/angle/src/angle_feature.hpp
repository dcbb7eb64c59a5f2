// The `angle` feature: the angle at vertex s1 between the legs a = s2 - s1 and b = s3 - s1
// (paper eq. 31; the first marker is the vertex).
//
// `form` picks how the angle is represented in component 0:
//   dot      kappa = a . b                       (eq. 31), m^2; smooth everywhere
//   cosine   kappa = a . b / (|a| |b|)           (the authors' code: target 0.78), unitless
//   radians  kappa = atan2(|a x b|, a . b) in [0, pi], rad
// With `keep_lengths`, components 1 and 2 are the leg lengths |a|, |b| (m) with targets their
// initial values and weight `length_weight` (setup.md: 1e3), the second sum of eq. 31.
//
// Component 0's target: `target` (in the form's unit), else the initial value (at the
// reference of setReference) + `target_offset`.
// Weights: `weights` with one entry applies to component 0 and the lengths get
// `length_weight`; with o entries it gives every component.
//
// Degenerate input, never NaN: a leg shorter than 1e-12 m makes cosine/radians (value and
// Jacobian) and the lengths' Jacobian throw RuntimeFault. The unsigned angle has no derivative
// at 0 and pi (collinear legs): the radians Jacobian throws RuntimeFault when sin(angle) < 1e-8
// -- use `cosine` or `dot` for tasks that pass through straight or folded angles.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "softafford/feature_descriptor.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"

namespace softafford::angle {

/// Parameters: markers, form, target, target_offset, keep_lengths, length_weight, weights.
std::shared_ptr<const ParameterSchema> angleSchema();

class AngleFeature : public FeatureDescriptor {
 public:
  enum class Form { Dot, Cosine, Radians };

  /// `params` validated against angleSchema(). Throws ConfigError for a target outside the
  /// form's range (cosine [-1, 1], radians [0, pi]) or target with a nonzero target_offset.
  AngleFeature(const Value& params, const PluginContext& context);

  void configure(int dimension, int marker_count) override;
  int size() const override { return keep_lengths_ ? 3 : 1; }
  std::vector<std::string> componentNames() const override;
  Vector value(const Vector& s) const override;
  void setReference(const Vector& s0) override;
  Matrix jacobian(const Vector& s) const override;
  Vector target() const override;
  Vector weights() const override { return weights_; }

  Form form() const { return form_; }

 private:
  struct Legs {
    Vector a, b;  // s2 - s1, s3 - s1
    double length_a, length_b;
  };
  Legs legs(const Vector& s) const;
  void requireConfigured() const;
  /// Throws RuntimeFault if a leg is shorter than the coincidence threshold.
  void requireLegs(const Legs& legs, const char* what) const;
  double angleValue(const Legs& legs) const;

  Value params_;
  std::string name_;
  Form form_ = Form::Dot;
  bool keep_lengths_ = false;
  int dimension_ = 0, marker_count_ = 0;
  int vertex_ = 0, end_a_ = 1, end_b_ = 2;  // pipeline-marker positions of s1, s2, s3
  Vector weights_;
  Vector reference_;  // s0 of setReference() (d*e, m); empty before
};

}  // namespace softafford::angle
