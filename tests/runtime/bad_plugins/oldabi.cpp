// Built with SOFTAFFORD_ABI_VERSION_OVERRIDE=2, the ABI before ControlInput::model became a
// ModelQuery* and features got setReference(): what a plugin built against that SDK reports.
// The loader must refuse it, naming both ABI versions.
#include "minimal_feature.hpp"

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, softafford::broken::MinimalFeature, "oldabi",
                  "0.0.1", "broken on purpose: the previous ABI", softafford::broken::emptySchema)
