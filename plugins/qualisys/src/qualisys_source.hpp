// `qualisys`: a SensorSource streaming labelled 3D markers from Qualisys Track Manager over
// the QTM RT protocol (TCP, little-endian port).
//
// Frames: QTM reports markers in mm in its global (mocap) frame; each pipeline marker i is
// QTM's label `labels[i]`, mapped to the tissue frame as p = R * (p_qtm / 1000) + t (m), with
// R (`rotation`, row-major) and t (`translation`, m) from the config. A 2D pipeline uses the
// x and y of p (the tissue plane is the tissue frame's xy plane). Occluded markers (NaN in
// QTM) are reported invalid, never as numbers.
//
// Unlabelled markers (`component: 3DNoLabels`): QTM streams the markers it sees without
// labels; each pipeline marker takes the nearest one within `association_gate` of where it was
// last associated (its rest position, from configureMarkers, before the first), each
// unlabelled marker at most once (marker_association.hpp); a marker with none within the gate
// is invalid in that frame and keeps its expected position.
//
// Threads: start() connects, completes the handshake and waits for the first frame, all
// bounded by connect_timeout (RuntimeFault if QTM cannot be reached, lacks a label or sends
// no frame); then a reader thread receives frames and keeps the
// newest; latest() only copies it under a mutex and never waits on the network. The frame's
// timestamp is the run time at which it was received (now - its age), so the core's
// sensor_timeout turns a stalled or dropped stream into a fault. A dropped connection is
// re-established by the reader with exponential back-off.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <softafford/plugin_context.hpp>
#include <softafford/sensor_source.hpp>
#include <softafford/value.hpp>

#include "qtm_connection.hpp"

namespace softafford::qualisys {

/// Counters for tests and the log (all since construction).
struct QualisysStats {
  std::uint64_t frames = 0;             ///< Data packets accepted
  std::uint64_t rejected = 0;           ///< packets rejected as malformed (logged)
  std::uint64_t connections = 0;        ///< successful handshakes
  std::uint64_t connection_losses = 0;  ///< dropped connections (each followed by a back-off)
  std::uint64_t events = 0;             ///< Event packets seen
  int last_event = -1;                  ///< the newest event number (-1: none yet)
  std::string version;                  ///< the negotiated protocol version, e.g. "1.28"
};

class QualisysSource final : public SensorSource {
 public:
  QualisysSource(const Value& params, const PluginContext& context);
  ~QualisysSource() override;

  void configureMarkers(int dimension, const Vector& rest_positions) override;
  void start() override;
  void stop() noexcept override;
  std::optional<MarkerFrame> latest(double now) override;

  QualisysStats stats() const;

 private:
  void handshake(QtmConnection& connection);
  Packet awaitReply(QtmConnection& connection, const char* what);
  void readerLoop();
  void stream(QtmConnection& connection);
  void accept(const Packet& packet);
  void reject(const std::string& why);
  void log(LogLevel level, const std::string& message);
  bool sleepFor(double seconds);  // false when stopping

  Value params_;
  Logger* logger_;
  std::string host_;
  int port_;
  int frequency_;
  std::vector<std::string> labels_;  // component 3D
  bool unlabelled_ = false;          // component 3DNoLabels
  double gate_ = 0.0;                // association_gate, m
  int marker_count_ = 0;
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d translation_;
  double connect_timeout_, frame_timeout_, reconnect_min_, reconnect_max_;
  ParseLimits limits_;
  int dimension_ = 0;

  std::vector<int> slot_;  // QTM label index of each pipeline marker (reader thread only)
  std::vector<Eigen::Vector3d> expected_;  // 3DNoLabels: tissue frame (reader thread only)
  std::unique_ptr<QtmConnection> connection_;
  std::thread reader_;
  std::atomic<bool> stopping_{false};
  std::mutex sleep_mutex_;
  std::condition_variable sleep_cv_;

  mutable std::mutex mutex_;  // guards everything below
  bool has_frame_ = false;
  MarkerFrame frame_;  // timestamp unused here; the receive time is kept instead
  std::chrono::steady_clock::time_point received_;
  QualisysStats stats_;
};

}  // namespace softafford::qualisys
