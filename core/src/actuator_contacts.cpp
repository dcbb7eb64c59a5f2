#include "actuator_contacts.hpp"

#include <string>

namespace softafford::core {
namespace {

void report(std::vector<Diagnostic>& out, const ConfigError& e) {
  out.insert(out.end(), e.diagnostics().begin(), e.diagnostics().end());
}

}  // namespace

void checkActuatorContacts(const Value& root, std::vector<Diagnostic>& out) {
  const Value* map = root.find("actuator_contacts");
  const Value* actuators = root.find("actuators");
  const Value* contacts = root.find("contacts");
  if (map && map->isNull()) map = nullptr;
  if (map && !(actuators && actuators->isList())) {
    if (!root.has("world")) return;  // no world, no actuators: checkSources reports it
    return report(out, root.errorAt("actuator_contacts",
                                    "a simulated world drives every contact itself; "
                                    "actuator_contacts applies to bench `actuators:`",
                                    "pipeline"));
  }
  if (!actuators || !actuators->isList()) return;
  const std::size_t count = actuators->asList().size();
  if (!map) {
    if (count > 1)
      report(out, root.errorAt("actuators",
                               std::to_string(count) +
                                   " actuators: say which contacts each drives with "
                                   "`actuator_contacts:` (one list per actuators entry, e.g. "
                                   "`actuator_contacts: [[0], [1]]`)",
                               "pipeline"));
    return;
  }
  if (!map->isList() || map->asList().size() != count)
    return report(
        out, map->error("expected one list of contact indices per actuators entry (" +
                            std::to_string(count) + "), e.g. [[0], [1]], got " + map->describe(),
                        "pipeline"));
  const std::size_t reported = out.size();
  const int contact_count =
      contacts && contacts->isList() ? static_cast<int>(contacts->asList().size()) : -1;
  std::vector<int> owner(contact_count > 0 ? contact_count : 0, -1);
  const auto& lists = map->asList();
  for (std::size_t a = 0; a < lists.size(); ++a) {
    if (!lists[a].isList() || lists[a].asList().empty()) {
      report(out, lists[a].error("expected the non-empty list of contact indices actuators[" +
                                     std::to_string(a) + "] drives, got " + lists[a].describe(),
                                 "pipeline"));
      continue;
    }
    for (const Value& entry : lists[a].asList()) {
      if (!entry.isInt() || entry.asInt() < 0) {
        report(out,
               entry.error("expected a contact index (an integer >= 0), got " + entry.describe(),
                           "pipeline"));
        continue;
      }
      if (contact_count < 0) continue;
      const std::int64_t k = entry.asInt();
      if (k >= contact_count) {
        report(out,
               entry.error("contact " + std::to_string(k) + " does not exist (the pipeline has " +
                               std::to_string(contact_count) + ")",
                           "pipeline"));
      } else if (owner[k] >= 0) {
        report(out, entry.error("contact " + std::to_string(k) + " is already driven by actuator " +
                                    std::to_string(owner[k]),
                                "pipeline"));
      } else {
        owner[k] = static_cast<int>(a);
      }
    }
  }
  for (int k = 0; k < contact_count && out.size() == reported; ++k)
    if (owner[k] < 0)
      report(out, map->error("contact " + std::to_string(k) + " has no actuator", "pipeline"));
}

std::vector<int> actuatorContacts(const Value& root, std::size_t actuator, int contact_count) {
  if (const Value* map = root.find("actuator_contacts"); map && !map->isNull())
    return map->asList().at(actuator).asIntList();
  std::vector<int> all(contact_count);
  for (int k = 0; k < contact_count; ++k) all[k] = k;
  return all;
}

}  // namespace softafford::core
