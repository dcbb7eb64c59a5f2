// The pipeline's `actuator_contacts:`: which contacts each bench actuator drives.
//
//   actuators: [{plugin: ur, ...}, {plugin: ur, ...}]
//   actuator_contacts: [[0], [1]]   # one list of indices into `contacts:` per actuators entry
//
// Every contact is driven by exactly one actuator. Without the key, a single actuator drives
// every contact (two or more actuators need it). A simulated world drives every contact
// itself: the key is then an error.
#pragma once

#include <cstddef>
#include <vector>

#include "softafford/config_error.hpp"
#include "softafford/value.hpp"

namespace softafford::core {

/// Checks `actuator_contacts` against `actuators` and `contacts` (the root validated by the
/// schema), appending one diagnostic per problem at the entry.
void checkActuatorContacts(const Value& root, std::vector<Diagnostic>& out);

/// The contacts actuator `actuator` drives (indices into `contacts:`), of a checked root.
std::vector<int> actuatorContacts(const Value& root, std::size_t actuator, int contact_count);

}  // namespace softafford::core
