// Registers the `distance` feature plugin.
#include "softafford/plugin.hpp"
#include "distance_feature.hpp"

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, softafford::distance::DistanceFeature, "distance",
                  "1.0.0", "distance between two markers, optionally kept on their initial line",
                  softafford::distance::distanceSchema)
