// BroydenEstimator: the model-free online estimate J_hat of the marker-action Jacobian ds/da
// ((d*e) x (d*l), dimensionless: m of marker motion per m of contact motion) used by the
// adaptive baseline (Navarro-Alarcon et al., paper ref. [24]; setup.md "Adaptive baseline").
//
// Update from the observed marker motion ds = s(k) - s(k-1) (d*e, m) and the action a applied
// in between (d*l, m), a rank-one (Broyden) correction of the prediction error r = ds - J a:
//   raw (the authors'):  J <- J + k r a^T            k in 1/m^2 (setup.md: k = 1e5)
//                        (= J - k W^T (W vec(J) - ds) with W = a^T (x) I, W vec(J) = J a)
//   normalized:          J <- J + k r a^T / (a^T a)  k dimensionless in (0, 2); k = 1 is
//                        Broyden's "good" update (the new J reproduces ds exactly)
// The error E = J - J_true then evolves as E <- E (I - g a a^T) with g = k (raw) or
// k / |a|^2 (normalized): it contracts along a when 0 < g |a|^2 < 2, so random probing
// drives it to 0. Updates with |a| <= min_action_norm are skipped (no information).
#pragma once

#include "softafford/types.hpp"

namespace softafford::adaptive {

struct BroydenSettings {
  double gain = 1e5;               ///< k: 1/m^2 (raw) or dimensionless (normalized)
  bool normalized = false;         ///< false: the authors' raw update
  double min_action_norm = 1e-12;  ///< m; smaller actions are not used
  double initial_value = 1.0;      ///< every entry of J_hat at reset (setup.md: all ones)
  /// J_hat = initial_value * I (rectangular identity) at reset instead of all entries. With
  /// all entries equal, J_hat^T g is parallel to the all-ones vector and every update adds
  /// r a^T with such an a, so the actions never leave that direction (see README.md).
  bool initial_identity = false;
};

class BroydenEstimator {
 public:
  explicit BroydenEstimator(BroydenSettings settings = {}) : settings_(settings) {}
  /// J_hat = initial_value everywhere (or times I), (marker_coordinates) x (action_size).
  void reset(int marker_coordinates, int action_size);
  /// J_hat = J0.
  void reset(const Matrix& J0) { jacobian_ = J0; }
  /// One update from ds (d*e, m) and a (d*l, m); returns false if skipped (small action).
  /// Throws std::invalid_argument on wrong sizes or non-finite input.
  bool update(const Vector& ds, const Vector& a);
  const Matrix& jacobian() const { return jacobian_; }
  const BroydenSettings& settings() const { return settings_; }

 private:
  BroydenSettings settings_;
  Matrix jacobian_;
};

}  // namespace softafford::adaptive
