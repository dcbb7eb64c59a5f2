// The core's safety filter between every controller and the actuators.
#pragma once

#include <string>

#include <vector>

#include "softafford/action_set.hpp"
#include "softafford/types.hpp"

namespace softafford::core {

struct SafetyVerdict {
  bool ok = true;  ///< false: a fault; the run stops every actuator
  int clamped_contacts = 0;
  std::string fault;  ///< why, when !ok
};

/// Checks a proposed action (d*l, m): rejects NaN/Inf and a wrong size, projects each
/// contact's displacement onto its action set when there are any (action_set_projection.hpp;
/// counted in clamped_contacts when it moves by more than kCountTolerance * max_norm), and
/// clamps it to `max_norm` (m), keeping its direction.
///
/// A displacement a controller already scaled to the limit (a *= max_norm / |a|) may come
/// out an ulp above it: it is rescaled like any other, but counted in `clamped_contacts`
/// only when it exceeds the limit by more than kCountTolerance (relative), so that the
/// count says how often the controller asked for more than the limit.
class SafetyFilter {
 public:
  /// Relative excess over max_norm below which a clamp is rounding, not counted (1e-9:
  /// far above the ~1e-16 of a rescaled vector, far below any physical excess).
  static constexpr double kCountTolerance = 1e-9;

  /// `action_sets`: one per contact, or empty (none).
  SafetyFilter(int dimension, int contacts, double max_norm,
               std::vector<ActionSet> action_sets = {});
  SafetyVerdict apply(Vector& action) const;
  /// Sensor data older than `timeout` (s) at time `now`, or none at all, is a fault.
  static SafetyVerdict checkSensorAge(double now, double frame_time, double timeout);

 private:
  int dimension_;
  int contacts_;
  double max_norm_;
  std::vector<ActionSet> action_sets_;
};

}  // namespace softafford::core
