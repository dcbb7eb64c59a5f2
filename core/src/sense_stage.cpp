#include "sense_stage.hpp"

#include <limits>

#include "safety_filter.hpp"

namespace softafford::core {

MarkerHold::MarkerHold(const Vector& rest, int dimension)
    : held_(rest), dimension_(dimension), valid_(rest.size() / dimension, false) {}

void MarkerHold::update(const MarkerFrame& frame) {
  const int e = static_cast<int>(valid_.size());
  for (int i = 0; i < e; ++i) {
    valid_[i] = i < static_cast<int>(frame.valid.size()) && frame.valid[i];
    if (valid_[i])
      held_.segment(dimension_ * i, dimension_) =
          frame.positions.segment(dimension_ * i, dimension_);
  }
}

SenseStage::SenseStage(SensorSource& sensor, const Vector& rest, int dimension, double timeout)
    : sensor_(sensor),
      hold_(rest, dimension),
      timeout_(timeout),
      last_frame_time_(-std::numeric_limits<double>::infinity()) {}

SenseReading SenseStage::read(double t) {
  SenseReading reading;
  reading.frame = sensor_.latest(t);
  if (reading.frame) {
    hold_.update(*reading.frame);
    last_frame_time_ = reading.frame->timestamp;
  }
  if (auto age = SafetyFilter::checkSensorAge(t, last_frame_time_, timeout_); !age.ok)
    reading.fault = age.fault;
  return reading;
}

}  // namespace softafford::core
