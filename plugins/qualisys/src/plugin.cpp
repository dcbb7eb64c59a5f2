// Plugin entry point of `qualisys` (kind: sensor).
#include <softafford/plugin.hpp>

#include "qualisys_schema.hpp"
#include "qualisys_source.hpp"

SOFTAFFORD_PLUGIN(softafford::SensorSource, softafford::qualisys::QualisysSource, "qualisys",
                  "1.0.0",
                  "Qualisys QTM RT client: labelled 3D markers over TCP, mm to m, mocap-to-tissue "
                  "transform, occlusion as invalid, reconnects",
                  softafford::qualisys::qualisysSchema)
