#include "control_input_features.hpp"

#include <memory>
#include <mutex>
#include <string>

#include "softafford/config_error.hpp"

namespace softafford::testing::detail {
namespace {

void checkMarkers(const Vector& s, Index expected) {
  if (s.size() != expected)
    throw RuntimeFault("ControlInput::features: s has " + std::to_string(s.size()) +
                       " entries, expected " + std::to_string(expected));
}

Vector finite(Vector kappa) {
  if (!kappa.allFinite()) throw RuntimeFault("ControlInput::features: a non-finite kappa");
  return kappa;
}

class StackedFeatures final : public FeatureFunction {
 public:
  explicit StackedFeatures(std::vector<FeatureDescriptor*> features)
      : features_(std::move(features)) {}
  const std::vector<FeatureDescriptor*>& features() const { return features_; }
  int size() const override {
    int o = 0;
    for (const FeatureDescriptor* f : features_) o += f->size();
    return o;
  }
  Vector value(const Vector& s) const override {
    Vector kappa(size());
    Index row = 0;
    for (const FeatureDescriptor* f : features_) {
      const Vector part = f->value(s);
      if (part.size() != f->size())
        throw RuntimeFault("ControlInput::features: a feature's value() has the wrong size");
      kappa.segment(row, part.size()) = part;
      row += part.size();
    }
    return finite(std::move(kappa));
  }
  Matrix jacobian(const Vector& s) const override {
    Matrix J(size(), s.size());
    Index row = 0;
    for (const FeatureDescriptor* f : features_) {
      const Matrix part = f->jacobian(s);
      if (part.rows() != f->size() || part.cols() != s.size())
        throw RuntimeFault("ControlInput::features: a feature's jacobian() has the wrong size");
      J.middleRows(row, part.rows()) = part;
      row += part.rows();
    }
    return J;
  }

 private:
  std::vector<FeatureDescriptor*> features_;
};

class LinearFeatures final : public FeatureFunction {
 public:
  LinearFeatures(Vector kappa, Matrix dkappa_ds, Vector markers)
      : kappa_(std::move(kappa)), dkappa_ds_(std::move(dkappa_ds)), markers_(std::move(markers)) {}
  bool same(const Vector& kappa, const Matrix& dkappa_ds, const Vector& markers) const {
    auto equal = [](const auto& a, const auto& b) {
      return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
    };
    return equal(kappa_, kappa) && equal(dkappa_ds_, dkappa_ds) && equal(markers_, markers);
  }
  int size() const override { return static_cast<int>(kappa_.size()); }
  Vector value(const Vector& s) const override {
    checkMarkers(s, markers_.size());
    if (kappa_.size() == 0) return kappa_;
    return finite(kappa_ + dkappa_ds_ * (s - markers_));
  }
  Matrix jacobian(const Vector& s) const override {
    checkMarkers(s, markers_.size());
    if (kappa_.size() == 0) return Matrix::Zero(0, s.size());
    return dkappa_ds_;
  }

 private:
  Vector kappa_;
  Matrix dkappa_ds_;
  Vector markers_;
};

std::mutex& internMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

const FeatureFunction& stackedFeatures(const std::vector<FeatureDescriptor*>& features) {
  static std::vector<std::unique_ptr<StackedFeatures>> interned;
  std::lock_guard<std::mutex> lock(internMutex());
  for (const auto& f : interned)
    if (f->features() == features) return *f;
  interned.push_back(std::make_unique<StackedFeatures>(features));
  return *interned.back();
}

const FeatureFunction& linearFeatures(const Vector& kappa, const Matrix& dkappa_ds,
                                      const Vector& markers) {
  static std::vector<std::unique_ptr<LinearFeatures>> interned;
  std::lock_guard<std::mutex> lock(internMutex());
  for (const auto& f : interned)
    if (f->same(kappa, dkappa_ds, markers)) return *f;
  interned.push_back(std::make_unique<LinearFeatures>(kappa, dkappa_ds, markers));
  return *interned.back();
}

}  // namespace softafford::testing::detail
