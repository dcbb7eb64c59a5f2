// Actuator: moves one or more contact tools (robot arms, or a simulated world's grippers).
#pragma once

#include <string>
#include <vector>

#include "softafford/types.hpp"

namespace softafford {

/// Health of an actuator. Any fault makes the run loop stop every actuator.
struct ActuatorStatus {
  bool ok = true;
  std::string fault;  ///< what went wrong, when !ok
};

class Actuator {
 public:
  virtual ~Actuator() = default;
  /// Declares the contacts this actuator drives: their rest positions (d*k, m) in the world
  /// frame, in the order its commands will use. Throws ConfigError if it cannot.
  virtual void configureContacts(int dimension, const Vector& rest_positions) = 0;
  /// Connects and enables motion. Throws RuntimeFault on failure.
  virtual void start() {}
  /// Commands this step's displacement of each of its contacts (d*k, m) relative to their
  /// current position. Returns the status after the command.
  virtual ActuatorStatus command(const Vector& displacement) = 0;
  /// Current tool positions (d*k, m).
  virtual Vector toolPositions() const = 0;
  virtual ActuatorStatus status() const { return {}; }
  /// Stops all motion now (protective stop). Must be safe to call at any time, repeatedly,
  /// and from another thread while any other method runs: on an interrupt the core's
  /// watcher thread calls it within milliseconds of the signal while the control thread may
  /// still be inside command() or a simulated world's advanceTo(). It must not block for
  /// long (issue the stop and return), and later commands must not move the tools again.
  virtual void stop() noexcept = 0;
};

}  // namespace softafford
