#include "bench_tissue.hpp"

#include <chrono>
#include <stdexcept>

namespace softafford::fakes {

BenchTissue::BenchTissue(std::shared_ptr<SimulatedWorld> world, int dimension,
                         const Vector& contact_rest, const Vector& marker_rest,
                         std::vector<BenchArm> arms, FakeQtm& qtm, MocapTransform mocap,
                         double period)
    : world_(std::move(world)),
      dimension_(dimension),
      arms_(std::move(arms)),
      qtm_(qtm),
      mocap_(mocap),
      period_(period),
      contacts_(contact_rest) {
  if (contact_rest.size() != dimension * static_cast<Index>(arms_.size()))
    throw std::invalid_argument("bench tissue: one contact per arm");
  world_->configureContacts(dimension, contact_rest);
  world_->configureMarkers(dimension, marker_rest);
  static_cast<SensorSource&>(*world_).start();
  static_cast<Actuator&>(*world_).start();
  for (const BenchArm& arm : arms_) poses_.push_back(arm.fake->pose());
  {
    std::lock_guard lock(mutex_);
    publish(0.0);
  }
  thread_ = std::thread([this] { run(); });
}

BenchTissue::~BenchTissue() {
  quit_ = true;
  thread_.join();
  static_cast<Actuator&>(*world_).stop();
}

void BenchTissue::publish(double t) {
  const std::optional<MarkerFrame> frame = world_->latest(t);
  if (!frame) return;
  std::vector<std::array<float, 3>> mm;
  for (Index i = 0; i + dimension_ <= frame->positions.size(); i += dimension_) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    p.head(dimension_) = frame->positions.segment(i, dimension_);
    const Eigen::Vector3d q = 1000.0 * mocap_.rotation.transpose() * (p - mocap_.translation);
    mm.push_back({static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2])});
  }
  qtm_.setPositions(std::move(mm));
}

void BenchTissue::run() {
  while (!quit_) {
    std::vector<std::array<double, 6>> poses;
    for (const BenchArm& arm : arms_) poses.push_back(arm.fake->pose());
    if (poses != poses_) {
      std::lock_guard lock(mutex_);
      Vector now(contacts_.size());
      for (std::size_t a = 0; a < arms_.size(); ++a)
        now.segment(dimension_ * static_cast<Index>(a), dimension_) =
            arms_[a].frame.pointFromBase(Eigen::Vector3d(poses[a][0], poses[a][1], poses[a][2]));
      world_->command(now - contacts_);
      time_ += period_;
      world_->advanceTo(time_);
      contacts_ = now;
      poses_ = poses;
      publish(time_);
      ++updates_;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

Vector BenchTissue::trueMarkers() const {
  std::lock_guard lock(mutex_);
  return *world_->trueMarkerPositions();
}

Vector BenchTissue::contacts() const {
  std::lock_guard lock(mutex_);
  return contacts_;
}

}  // namespace softafford::fakes
