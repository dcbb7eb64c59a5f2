// Registers the `angle` feature plugin.
#include "softafford/plugin.hpp"
#include "angle_feature.hpp"

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, softafford::angle::AngleFeature, "angle", "1.0.0",
                  "angle at a vertex marker (dot product, cosine or radians), optional leg lengths",
                  softafford::angle::angleSchema)
