#include "softafford/plugin.hpp"
#include "ur_actuator.hpp"
#include "ur_schema.hpp"

SOFTAFFORD_PLUGIN(softafford::Actuator, softafford::ur::UrActuator, "ur", "0.1.0",
                  "Universal Robots arm over RTDE + a URScript follower with a watchdog",
                  softafford::ur::urSchema)
