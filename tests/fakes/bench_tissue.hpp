// A fake bench: a simulated phantom behind the fake UR arms and the fake QTM server, so that a
// hardware pipeline (configs/hardware/) closes its loop on loopback.
//
// A thread polls the fake arms' TCP poses (base frame, every 0.5 ms). When one has moved, each
// arm's TCP is taken to the tissue frame with that arm's `tissue_to_base` (ur::ArmFrame, as the
// driver does; 2D: projected onto its plane), the phantom (a SimulatedWorld, e.g. sim_tissue
// quasi-static) is commanded the contacts' displacement and advanced by one period, and its
// (noisy) markers are written to the fake QTM in QTM's frame and units:
//   p_mocap_mm = 1000 * R^T (p_tissue - t)    (R, t: the sensor's `rotation`, `translation`)
// with z = 0 for a 2D pipeline. The phantom never sees the pipeline: only the arms' motion.
#pragma once

#include <Eigen/Dense>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "arm_frame.hpp"
#include "fake_qtm.hpp"
#include "fake_ur_controller.hpp"
#include "softafford/simulated_world.hpp"

namespace softafford::fakes {

struct BenchArm {
  const FakeUrController* fake = nullptr;
  ur::ArmFrame frame;  ///< the arm's tissue_to_base (and plane), as in the pipeline
};

struct MocapTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R: p_tissue = R p_mocap + t
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< t, m
};

class BenchTissue {
 public:
  /// `world`: created, not configured; `contact_rest` (d per arm, arm order) and
  /// `marker_rest` (d per marker, the QTM label order) in the tissue frame, m; `period` the
  /// world time advanced per update (s).
  BenchTissue(std::shared_ptr<SimulatedWorld> world, int dimension, const Vector& contact_rest,
              const Vector& marker_rest, std::vector<BenchArm> arms, FakeQtm& qtm,
              MocapTransform mocap, double period);
  ~BenchTissue();
  BenchTissue(const BenchTissue&) = delete;
  BenchTissue& operator=(const BenchTissue&) = delete;

  /// The phantom's true markers now (tissue frame, d per marker, no noise).
  Vector trueMarkers() const;
  /// The contact positions last applied to the phantom (tissue frame).
  Vector contacts() const;
  int updates() const { return updates_; }  ///< world advances so far

 private:
  void run();
  void publish(double t);  // under mutex_

  std::shared_ptr<SimulatedWorld> world_;
  int dimension_;
  std::vector<BenchArm> arms_;
  FakeQtm& qtm_;
  MocapTransform mocap_;
  double period_;
  mutable std::mutex mutex_;
  Vector contacts_;
  std::vector<std::array<double, 6>> poses_;
  double time_ = 0.0;
  std::atomic<int> updates_{0};
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

}  // namespace softafford::fakes
