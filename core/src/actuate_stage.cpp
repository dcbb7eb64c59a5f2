#include "actuate_stage.hpp"

namespace softafford::core {

ActuateStage::ActuateStage(std::vector<ActuatorBinding>& bindings, int dimension,
                           const Vector& contact_rest)
    : bindings_(bindings), dimension_(dimension), tool_positions_(contact_rest) {}

std::string ActuateStage::command(const Vector& action) {
  const int d = dimension_;
  for (auto& binding : bindings_) {
    Vector sub(d * static_cast<int>(binding.contacts.size()));
    for (std::size_t j = 0; j < binding.contacts.size(); ++j)
      sub.segment(d * j, d) = action.segment(d * binding.contacts[j], d);
    const ActuatorStatus status = binding.actuator->command(sub);
    if (!status.ok) return binding.name + ": " + status.fault;
    const Vector tools = binding.actuator->toolPositions();
    for (std::size_t j = 0; j < binding.contacts.size() && tools.size() == sub.size(); ++j)
      tool_positions_.segment(d * binding.contacts[j], d) = tools.segment(d * j, d);
  }
  return {};
}

}  // namespace softafford::core
