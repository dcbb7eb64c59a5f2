// The plugin's single entry point: registers PolygonAreaFeature as feature `polygon_area`.
#include <softafford/plugin.hpp>

#include "polygon_area_feature.hpp"

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, example::PolygonAreaFeature, "polygon_area",
                  "0.1.0", "area enclosed by a polygon of markers (example plugin)",
                  example::polygonAreaSchema)
