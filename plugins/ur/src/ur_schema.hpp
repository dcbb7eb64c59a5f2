// The `ur` plugin's parameters (docs/hardware.md explains each).
#pragma once

#include <memory>

#include "softafford/parameter_schema.hpp"

namespace softafford::ur {
std::shared_ptr<const ParameterSchema> urSchema();
}
