// The run loop's world stage: a simulated world advances to the end of the control period;
// the strain (the world's true one, else the model's) is tracked; VTK frames are written.
#pragma once

#include <optional>
#include <string>

#include "softafford/deformation_model.hpp"
#include "softafford/simulated_world.hpp"

namespace softafford::core {

class WorldStage {
 public:
  /// `world` and `model` may be null (on the bench there is no world; the strain then comes
  /// from the model, if any). `measure`: the pipeline's strain measure. With a world and
  /// frames_every > 0, creates `frames_dir` and writes a frame every frames_every steps.
  WorldStage(SimulatedWorld* world, DeformationModel* model, StrainMeasure measure,
             int frames_every, std::string frames_dir);
  /// Frame 0: the world before any action (no marker targets yet).
  void writeInitialFrame();
  /// Advances a simulated world to run time `t` (s); nothing on the bench.
  void advanceTo(double t);
  /// After the actions of control step `step` (at time t, s): advances to t + dt, updates
  /// the run's strain figures, writes frame step + 1 every frames_every steps with
  /// `marker_targets` (d*e, m). Returns the max element strain now, nullopt if unknown.
  std::optional<double> afterStep(int step, double t, double dt, const Vector& marker_targets);
  /// Max over steps and elements, and the total strain energy after the last step.
  std::optional<double> maxStrain() const { return max_strain_; }
  std::optional<double> finalTotalStrain() const { return final_total_strain_; }

 private:
  std::optional<double> currentMaxStrain(double* total) const;
  SimulatedWorld* world_;
  DeformationModel* model_;
  StrainMeasure measure_;
  int frames_every_;
  std::string frames_dir_;
  std::optional<double> max_strain_, final_total_strain_;
};

}  // namespace softafford::core
