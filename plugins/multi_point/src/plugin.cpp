// Registers the `multi_point` feature plugin.
#include "softafford/plugin.hpp"
#include "multi_point_feature.hpp"

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, softafford::multi_point::MultiPointFeature,
                  "multi_point", "1.0.0", "positions of chosen markers, stacked",
                  softafford::multi_point::multiPointSchema)
