#pragma once
// Reads the recogniser's settings from any ParamSource (config/recogniser.yaml holds the defaults users edit).
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/recognition/belief_filter.h"
#include "fleet_mapping/recognition/recogniser_settings.h"

namespace fleet_mapping {
namespace recognition {

SegmentationSettings readSegmentationSettings(const ParamSource& p);  // validate; throw SettingsError
DescriptorSettings readDescriptorSettings(const ParamSource& p);
BeliefSettings readBeliefSettings(const ParamSource& p);

}  // namespace recognition
}  // namespace fleet_mapping
