#pragma once
// Reads the explorer's settings from any ParamSource (config/exploration.yaml holds the defaults users edit):
// top-level cycle keys, and the detector, filter and assigner under rrt/, filter/ and assigner/.
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/exploration/explorer.h"

namespace fleet_mapping {
namespace exploration {

ExplorerSettings readExplorerSettings(const ParamSource& p);  // validates; throws SettingsError

}  // namespace exploration
}  // namespace fleet_mapping
