// The FeatureFunction a ControlInputBuilder puts in ControlInput::features. The input is a
// plain value that outlives the builder (ControlInputBuilder(...).build() is the usual
// spelling), so the function cannot live in the builder: each distinct one is interned here
// for the life of the process (the set of distinct feature lists and direct features a test
// builds is small), and equal requests share one instance.
#pragma once

#include <vector>

#include "softafford/feature_descriptor.hpp"
#include "softafford/feature_function.hpp"

namespace softafford::testing::detail {

/// The stacked features (feature() calls, in order) at any s: kappa = [f_1(s); f_2(s); ...].
/// A view over the descriptors: they must outlive the input (as the model does).
const FeatureFunction& stackedFeatures(const std::vector<FeatureDescriptor*>& features);

/// Features given directly (features()): their first-order expansion about the markers s_m,
/// kappa(s) = kappa + dkappa/ds (s - s_m), dkappa/ds constant, which equals the given kappa
/// and dkappa/ds at s_m.
const FeatureFunction& linearFeatures(const Vector& kappa, const Matrix& dkappa_ds,
                                      const Vector& markers);

}  // namespace softafford::testing::detail
