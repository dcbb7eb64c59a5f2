// SimulatedWorld: a simulated tissue that is the sensor and the actuators at once.
#pragma once

#include <optional>
#include <string>

#include "softafford/actuator.hpp"
#include "softafford/sensor_source.hpp"
#include "softafford/strain.hpp"
#include "softafford/types.hpp"

namespace softafford {

/// The world's true strain state (not the controller's model).
struct WorldStrain {
  double max_strain = 0.0;           ///< max over elements of the pipeline's strain measure
  double total_strain_energy = 0.0;  ///< sum_e 1/2 V_e sum_k (s_k - 1)^2
};

class SimulatedWorld : public SensorSource, public Actuator {
 public:
  /// Advances the simulation to run time `t` (s), in its own substeps. Called once per control
  /// period after command(). Throws RuntimeFault when its solver fails.
  virtual void advanceTo(double t) = 0;
  /// True strain now, in `measure` (the one the pipeline's strain limit uses).
  virtual std::optional<WorldStrain> strain(StrainMeasure measure) const {
    (void)measure;
    return std::nullopt;
  }
  /// True marker positions now (d*e, m, world frame, pipeline order): without the sensor's
  /// noise, latency or dropouts. nullopt if the world does not know them.
  virtual std::optional<Vector> trueMarkerPositions() const { return std::nullopt; }
  /// How many of the world's own solver steps (substeps) so far did not reach their tolerance
  /// (a chosen fixed iteration budget is no failure): summary.json `unconverged_world_steps`.
  virtual int unconvergedSteps() const { return 0; }
  /// Writes visualisation frames (VTK .vtu, plus a .pvd series index) into `directory` for
  /// control step `step` at time `t`; `marker_targets` (d*e, m) may be empty. Optional.
  virtual void writeFrame(const std::string& directory, int step, double t,
                          const Vector& marker_targets) {
    (void)directory, (void)step, (void)t, (void)marker_targets;
  }
};

}  // namespace softafford
