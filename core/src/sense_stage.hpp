// The run loop's sense stage: the newest marker frame, each marker held at its last valid
// position, and the sensor-age check (stale data stops the run).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "softafford/sensor_source.hpp"

namespace softafford::core {

/// Holds the last valid position of each marker (the rest position until first seen).
class MarkerHold {
 public:
  MarkerHold(const Vector& rest, int dimension);
  void update(const MarkerFrame& frame);
  const Vector& positions() const { return held_; }          ///< d*e, m
  const std::vector<bool>& valid() const { return valid_; }  ///< e; valid in the last frame

 private:
  Vector held_;
  int dimension_;
  std::vector<bool> valid_;
};

/// What one step sensed.
struct SenseReading {
  std::optional<MarkerFrame> frame;  ///< the sensor's newest frame, if it has one
  std::string fault;                 ///< non-empty: the newest frame is stale (or none came)
};

class SenseStage {
 public:
  /// `rest` (d*e, m): marker positions until first seen; `timeout` (s): the pipeline's
  /// sensor_timeout. Does not own the sensor.
  SenseStage(SensorSource& sensor, const Vector& rest, int dimension, double timeout);
  /// Asks the sensor for its newest frame at run time `t` (s), updates the held markers, and
  /// checks the age of the newest frame ever received against the timeout.
  SenseReading read(double t);
  const Vector& markers() const { return hold_.positions(); }  ///< held, d*e, m
  const std::vector<bool>& valid() const { return hold_.valid(); }

 private:
  SensorSource& sensor_;
  MarkerHold hold_;
  double timeout_;
  double last_frame_time_;
};

}  // namespace softafford::core
