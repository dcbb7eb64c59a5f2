// SensorSource: marker measurements (motion capture, or a simulated world).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "softafford/types.hpp"

namespace softafford {

/// One frame of marker positions in the world frame.
struct MarkerFrame {
  std::uint64_t frame = 0;  ///< the source's frame counter
  double timestamp = 0.0;   ///< s, on the run clock (the time the frame was captured)
  Vector positions;         ///< d*e, m; entries of invalid markers are unspecified
  std::vector<bool> valid;  ///< e entries; false: occluded or dropped in this frame
};

class SensorSource {
 public:
  virtual ~SensorSource() = default;
  /// Declares the markers to track: their rest positions (d*e, m) in the world frame, in
  /// pipeline order. A real tracker uses them to label its markers; a simulated world
  /// embeds them in its mesh. Throws ConfigError if it cannot track them.
  virtual void configureMarkers(int dimension, const Vector& rest_positions) = 0;
  /// Opens the stream. Throws RuntimeFault when the device cannot be reached.
  virtual void start() {}
  virtual void stop() noexcept {}
  /// The newest frame at run time `now` (s), or nullopt if none has arrived yet. Never
  /// blocks longer than the source's own timeout. Throws RuntimeFault on a broken stream.
  virtual std::optional<MarkerFrame> latest(double now) = 0;
  /// Rest position of node `index` of the mesh that pipeline node indices refer to when the
  /// pipeline has no model (a simulated world can say; a tracker cannot).
  virtual std::optional<Vector> referenceNodePosition(int index) const {
    (void)index;
    return std::nullopt;
  }
};

}  // namespace softafford
