#include "run_settings.hpp"

namespace softafford::core {

RunSettings readRunSettings(const Value& root, int feature_size, const ControlLimits& limits) {
  RunSettings settings;
  const Value& output = root.at("output");
  settings.output.log = output.getBool("log");
  settings.output.frames_every = static_cast<int>(output.getInt("frames_every"));
  settings.target_frames = static_cast<int>(root.getInt("target_frames"));
  settings.affordance_radius = limits.max_action_norm;
  if (const Value* affordance = root.find("affordance");
      affordance && affordance->has("action_radius"))
    settings.affordance_radius = affordance->getReal("action_radius");
  settings.stop = StopCriteria(root.at("stop"), feature_size);
  return settings;
}

}  // namespace softafford::core
