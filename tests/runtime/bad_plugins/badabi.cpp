// Built with SOFTAFFORD_ABI_VERSION_OVERRIDE=999: the loader must refuse it, naming both
// ABI versions.
#include "minimal_feature.hpp"

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, softafford::broken::MinimalFeature, "badabi",
                  "0.0.1", "broken on purpose: wrong ABI", softafford::broken::emptySchema)
