// The run loop's actuate stage: the filtered action split over the actuators, and the tool
// positions they report.
#pragma once

#include <string>
#include <vector>

#include "pipeline.hpp"

namespace softafford::core {

class ActuateStage {
 public:
  /// `bindings`: each actuator and the pipeline contacts it drives (not owned).
  /// `contact_rest` (d*l, m): the tool positions until an actuator reports them.
  ActuateStage(std::vector<ActuatorBinding>& bindings, int dimension, const Vector& contact_rest);
  /// Commands each actuator in turn with its contacts' entries of `action` (d*l, m), in its
  /// binding's order, and takes the tool positions it reports (one that reports a wrong
  /// size keeps its contacts' previous positions). Returns "" or "<name>: <fault>" of the
  /// first actuator that faults; the ones after it are not commanded.
  std::string command(const Vector& action);
  const Vector& toolPositions() const { return tool_positions_; }  ///< d*l, m

 private:
  std::vector<ActuatorBinding>& bindings_;
  int dimension_;
  Vector tool_positions_;
};

}  // namespace softafford::core
