#include "feature_stack.hpp"

#include <cmath>

#include "softafford/config_error.hpp"

namespace softafford::core {

void FeatureStack::add(std::shared_ptr<FeatureDescriptor> feature, std::string name) {
  Entry entry{std::move(feature), std::move(name), size_, 0};
  entry.size = entry.feature->size();
  const std::string label = "f" + std::to_string(entries_.size()) + "_" + entry.name;
  if (entry.size < 0) throw RuntimeFault(label + ": negative size()");
  const auto names = entry.feature->componentNames();
  if (static_cast<int>(names.size()) != entry.size) {
    throw RuntimeFault(label + ": componentNames() has " + std::to_string(names.size()) +
                       " entries, size() is " + std::to_string(entry.size));
  }
  const Vector w = entry.feature->weights();
  if (w.size() != entry.size) {
    throw RuntimeFault(label + ": weights() has " + std::to_string(w.size()) +
                       " entries, size() is " + std::to_string(entry.size));
  }
  for (Index k = 0; k < w.size(); ++k) {
    if (!std::isfinite(w[k]) || w[k] < 0.0) {
      throw RuntimeFault(label + ": weight of component " + names[k] + " is " +
                         std::to_string(w[k]) + " (must be finite and >= 0)");
    }
  }
  Vector weights(size_ + entry.size);
  weights << weights_, w;
  weights_ = std::move(weights);
  size_ += entry.size;
  entries_.push_back(std::move(entry));
}

std::string FeatureStack::label(int i) const {
  return "f" + std::to_string(i) + "_" + entries_.at(i).name;
}

std::vector<std::string> FeatureStack::componentNames() const {
  std::vector<std::string> names;
  names.reserve(size_);
  for (int i = 0; i < featureCount(); ++i) {
    for (const auto& component : entries_[i].feature->componentNames())
      names.push_back(label(i) + "." + component);
  }
  return names;
}

void FeatureStack::checkResult(int i, const Vector& result, const char* what) const {
  if (result.size() != entries_[i].size) {
    throw RuntimeFault(label(i) + ": " + what + " has " + std::to_string(result.size()) +
                       " entries, size() is " + std::to_string(entries_[i].size));
  }
  if (!result.allFinite()) throw RuntimeFault(label(i) + ": " + what + " is not finite");
}

Vector FeatureStack::value(const Vector& s) const {
  Vector kappa(size_);
  for (int i = 0; i < featureCount(); ++i) {
    const Vector v = entries_[i].feature->value(s);
    checkResult(i, v, "value()");
    kappa.segment(entries_[i].offset, entries_[i].size) = v;
  }
  return kappa;
}

Matrix FeatureStack::jacobian(const Vector& s) const {
  Matrix J(size_, s.size());
  for (int i = 0; i < featureCount(); ++i) {
    const Matrix Ji = entries_[i].feature->jacobian(s);
    if (Ji.rows() != entries_[i].size || Ji.cols() != s.size()) {
      throw RuntimeFault(label(i) + ": jacobian() is " + std::to_string(Ji.rows()) + " x " +
                         std::to_string(Ji.cols()) + ", expected " +
                         std::to_string(entries_[i].size) + " x " + std::to_string(s.size()));
    }
    if (!Ji.allFinite()) throw RuntimeFault(label(i) + ": jacobian() is not finite");
    J.middleRows(entries_[i].offset, entries_[i].size) = Ji;
  }
  return J;
}

void FeatureStack::setReference(const Vector& s0) {
  for (const Entry& entry : entries_) entry.feature->setReference(s0);
}

Vector FeatureStack::target(const Vector& s0) {
  setReference(s0);
  Vector kappa_target(size_);
  for (int i = 0; i < featureCount(); ++i) {
    const Vector t = entries_[i].feature->target();
    checkResult(i, t, "target()");
    kappa_target.segment(entries_[i].offset, entries_[i].size) = t;
  }
  return kappa_target;
}

Vector FeatureStack::lossGradientFeatures(const Vector& kappa, const Vector& kappa_target) const {
  if (kappa.size() != size_ || kappa_target.size() != size_) {
    throw RuntimeFault("feature loss: kappa has " + std::to_string(kappa.size()) +
                       " entries and kappa* " + std::to_string(kappa_target.size()) +
                       ", the feature stack has " + std::to_string(size_));
  }
  return weights_.cwiseProduct(kappa - kappa_target);
}

double FeatureStack::loss(const Vector& kappa, const Vector& kappa_target) const {
  return 0.5 * (kappa - kappa_target).dot(lossGradientFeatures(kappa, kappa_target));
}

Vector FeatureStack::lossGradient(const Vector& kappa, const Vector& kappa_target,
                                  const Matrix& dkappa_ds) const {
  if (dkappa_ds.rows() != size_) {
    throw RuntimeFault("feature loss gradient: dkappa/ds has " + std::to_string(dkappa_ds.rows()) +
                       " rows, the feature stack has " + std::to_string(size_));
  }
  return dkappa_ds.transpose() * lossGradientFeatures(kappa, kappa_target);
}

Vector FeatureStack::lossGradient(const Vector& s, const Vector& kappa_target) const {
  return lossGradient(value(s), kappa_target, jacobian(s));
}

bool FeatureStack::targetMarkerPositions(const Vector& s0, Vector& positions,
                                         std::vector<bool>& used) {
  constexpr double kAgreement = 1e-12;  // m
  setReference(s0);
  if (positions.size() != s0.size()) positions = s0;
  used.clear();
  std::vector<int> owner;  // marker -> feature that set its target
  bool any = false;
  for (int i = 0; i < featureCount(); ++i) {
    Vector feature_positions = positions;
    std::vector<bool> feature_used;
    if (!entries_[i].feature->targetMarkerPositions(feature_positions, feature_used)) continue;
    const std::size_t e = feature_used.size();
    if (e == 0 || s0.size() % static_cast<Index>(e) != 0 || feature_positions.size() != s0.size()) {
      throw RuntimeFault(label(i) + ": targetMarkerPositions() gave " + std::to_string(e) +
                         " marker flags and " + std::to_string(feature_positions.size()) +
                         " coordinates for " + std::to_string(s0.size()) + " marker coordinates");
    }
    if (used.empty()) {
      used.assign(e, false);
      owner.assign(e, -1);
    } else if (used.size() != e) {
      throw RuntimeFault(label(i) + ": targetMarkerPositions() reports " + std::to_string(e) +
                         " markers, an earlier feature " + std::to_string(used.size()));
    }
    const Index d = s0.size() / static_cast<Index>(e);
    for (std::size_t m = 0; m < e; ++m) {
      if (!feature_used[m]) continue;
      const auto target = feature_positions.segment(d * static_cast<Index>(m), d);
      if (!target.allFinite()) {
        throw RuntimeFault(label(i) + ": target position of marker " + std::to_string(m) +
                           " is not finite");
      }
      if (used[m] &&
          (target - positions.segment(d * static_cast<Index>(m), d)).cwiseAbs().maxCoeff() >
              kAgreement) {
        throw RuntimeFault(label(i) + " and " + label(owner[m]) +
                           " give different target positions for marker " + std::to_string(m));
      }
      positions.segment(d * static_cast<Index>(m), d) = target;
      used[m] = true;
      owner[m] = i;
    }
    any = true;
  }
  return any;
}

}  // namespace softafford::core
