// The parameters of the `qualisys` sensor plugin.
#pragma once

#include <memory>

#include <softafford/parameter_schema.hpp>

namespace softafford::qualisys {

std::shared_ptr<const ParameterSchema> qualisysSchema();

}  // namespace softafford::qualisys
