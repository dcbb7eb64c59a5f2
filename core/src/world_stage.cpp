#include "world_stage.hpp"

#include <algorithm>
#include <filesystem>

namespace softafford::core {

WorldStage::WorldStage(SimulatedWorld* world, DeformationModel* model, StrainMeasure measure,
                       int frames_every, std::string frames_dir)
    : world_(world),
      model_(model),
      measure_(measure),
      frames_every_(frames_every),
      frames_dir_(std::move(frames_dir)) {
  if (frames_every_ > 0 && world_) std::filesystem::create_directories(frames_dir_);
}

void WorldStage::writeInitialFrame() {
  if (frames_every_ > 0 && world_) world_->writeFrame(frames_dir_, 0, 0.0, Vector());
}

void WorldStage::advanceTo(double t) {
  if (world_) world_->advanceTo(t);
}

std::optional<double> WorldStage::currentMaxStrain(double* total) const {
  if (world_) {
    if (auto strain = world_->strain(measure_)) {
      *total = strain->total_strain_energy;
      return strain->max_strain;
    }
    return std::nullopt;
  }
  if (!model_) return std::nullopt;
  Vector per_element;
  model_->strain(measure_, per_element);
  *total = model_->totalStrainEnergy();
  return per_element.size() ? std::optional<double>(per_element.maxCoeff()) : std::nullopt;
}

std::optional<double> WorldStage::afterStep(int step, double t, double dt,
                                            const Vector& marker_targets) {
  advanceTo(t + dt);
  double total_strain = 0.0;
  const std::optional<double> max_strain = currentMaxStrain(&total_strain);
  if (max_strain) {
    max_strain_ = std::max(max_strain_.value_or(*max_strain), *max_strain);
    final_total_strain_ = total_strain;
  }
  if (frames_every_ > 0 && world_ && step % frames_every_ == 0)
    world_->writeFrame(frames_dir_, step + 1, t + dt, marker_targets);  // state after the step
  return max_strain;
}

}  // namespace softafford::core
